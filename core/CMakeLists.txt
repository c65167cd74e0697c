# core/ holds several targets, bottom to top:
#   trackdyn_base  errors and units (every module may use it)
#   trackdyn_case  the TOML case reader                      (core/case.cmake)
#   trackdyn_h5    the HDF5 writer                           (core/h5.cmake)
#   trackdyn_core  state layout, right-hand side, integration, static equilibrium (core/sim.cmake)
#   trackdyn_sweep the sweep engine: cases of [sweep], child processes, summary table (core/sweep.cmake)
# Each part's file lists its sources; every part is required (a missing file is a configure error).
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(trackdyn_base
  src/error.cpp
  src/units.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
target_include_directories(trackdyn_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackdyn_base PUBLIC Eigen3::Eigen PRIVATE trackdyn_warnings)

include(case.cmake)
include(h5.cmake)
include(sim.cmake)
include(sweep.cmake)
