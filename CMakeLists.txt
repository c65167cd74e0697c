cmake_minimum_required(VERSION 3.25)
project(trackdyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRACKDYN_TESTS "Build the Catch2 test suite" ON)
option(TRACKDYN_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(TRACKDYN_NATIVE "Optimise for this machine's processor (-march=native)" ON)
set(TRACKDYN_SANITIZE "" CACHE STRING "Sanitizers for a checking build, e.g. address,undefined")
option(TRACKDYN_NAN_INIT "Checking build: Eigen objects, state, workspace and scratch buffers start as quiet NaN" OFF)
option(TRACKDYN_FUZZ "Build the libFuzzer harnesses fuzz/fuzz_* (clang only; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX HL)
find_package(tomlplusplus REQUIRED)
# Spectra (Debian libspectra-dev, header-only): Arnoldi Ritz values of the RHS Jacobian (core/src/stability.cpp).
find_package(spectra 1.0 REQUIRED)
# MPI for `mpirun -n R trackdyn sweep ...` (rank r runs the cases i with i % R == r); on by default when an MPI C
# library is found (Debian: libopenmpi-dev).
find_package(MPI COMPONENTS C QUIET)
option(TRACKDYN_MPI "Build trackdyn sweep with MPI (ranks share the cases under mpirun)" ${MPI_C_FOUND})
if(TRACKDYN_MPI AND NOT MPI_C_FOUND)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

# One interface target carries the warning flags (and sanitizers) for every project target.
add_library(trackdyn_warnings INTERFACE)
target_compile_options(trackdyn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(TRACKDYN_NATIVE)
  # AVX-512 is left out: GCC 12 warns falsely (-Wmaybe-uninitialized) inside its own AVX-512 headers with Eigen.
  target_compile_options(trackdyn_warnings INTERFACE -march=native -mno-avx512f)
endif()
if(TRACKDYN_SANITIZE)
  target_compile_options(trackdyn_warnings INTERFACE -fsanitize=${TRACKDYN_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(trackdyn_warnings INTERFACE -fsanitize=${TRACKDYN_SANITIZE})
endif()
if(TRACKDYN_NAN_INIT)
  # A read of an unset entry then turns the results non-finite (core/include/trackdyn/core/scratch.hpp).
  target_compile_definitions(trackdyn_warnings INTERFACE EIGEN_INITIALIZE_MATRICES_BY_NAN TRACKDYN_NAN_INIT)
endif()
if(TRACKDYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRACKDYN_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14; got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every library the harnesses link gets libFuzzer's coverage instrumentation; any sanitizer report aborts.
  target_compile_options(trackdyn_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(trackdyn_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The git version is taken at build time, not here: core/git_version.cmake (target trackdyn_version).

add_subdirectory(core)       # trackdyn_base (errors, units) and trackdyn_core (simulation)
add_subdirectory(modes)
add_subdirectory(contact)
add_subdirectory(vehicle)
add_subdirectory(app)

if(TRACKDYN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)  # the fuzz harnesses (TRACKDYN_FUZZ) and their corpus replays (TRACKDYN_TESTS)
if(TRACKDYN_BENCHMARKS)
  add_subdirectory(bench)
endif()
