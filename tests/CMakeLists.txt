find_package(Catch2 2 REQUIRED)
include(Catch)

# The Catch2 main is compiled once and shared by every test program.
add_library(trackdyn_catch_main OBJECT catch_main.cpp)
target_link_libraries(trackdyn_catch_main PUBLIC Catch2::Catch2)

# trackdyn_add_test(NAME SOURCES ... LIBS ...): one test program per area, registered with CTest.
# Tests find bundled files through the TRACKDYN_SOURCE_DIR environment variable.
function(trackdyn_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:trackdyn_catch_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_LIBS} trackdyn_warnings)
  catch_discover_tests(${name} PROPERTIES ENVIRONMENT "TRACKDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# One folder per area, mirroring the source tree.
foreach(area base modes contact vehicle case h5 sim sweep cli robust python notebooks studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
