# fuzz/: libFuzzer harnesses of the input readers (docs/fuzzing.md). One source per harness defines
# LLVMFuzzerTestOneInput; it is linked two ways:
#   fuzz_<harness>         with libFuzzer (TRACKDYN_FUZZ=ON, clang; scripts/fuzz.sh builds and runs them)
#   fuzz_replay_<harness>  with replay_main.cpp (any compiler): the ctest test fuzz_replay_<harness>
#                          feeds it every file of corpus/<harness> (the minimised corpus, rewritten by
#                          FUZZ_MERGE=1 scripts/fuzz.sh) and regressions/<harness> (each input that
#                          once crashed, hung or broke a contract; kept by hand) once.
set(fuzz_harnesses case units csv override)
set(fuzz_libs_case trackdyn_case)
set(fuzz_libs_units trackdyn_base)
set(fuzz_libs_csv trackdyn_contact)
set(fuzz_libs_override trackdyn_case)

foreach(h IN LISTS fuzz_harnesses)
  if(TRACKDYN_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.cpp)
    target_link_libraries(fuzz_${h} PRIVATE ${fuzz_libs_${h}} trackdyn_warnings)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
  if(TRACKDYN_TESTS)
    add_executable(fuzz_replay_${h} fuzz_${h}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${h} PRIVATE ${fuzz_libs_${h}} trackdyn_warnings)
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    endif()
    add_test(NAME fuzz_replay_${h} COMMAND fuzz_replay_${h} ${dirs})
    set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS fast TIMEOUT 120)
  endif()
endforeach()
