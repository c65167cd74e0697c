# trackdyn_sweep: the sweep engine (docs/cli.md `trackdyn sweep`): the cases of [sweep], their child processes and
# the summary table. Included by core/CMakeLists.txt. POSIX (fork/exec); MPI stays in the program (app/).
add_library(trackdyn_sweep
  src/sweep.cpp
  src/sweep_runner.cpp
  src/sweep_summary.cpp
)
target_include_directories(trackdyn_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trackdyn_sweep PUBLIC trackdyn_core trackdyn_case trackdyn_h5 PRIVATE trackdyn_warnings)
