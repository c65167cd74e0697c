trackdyn_add_test(test_case
  SOURCES units_test.cpp case_reader_test.cpp case_override_test.cpp case_bad_files_test.cpp
          strict_input_test.cpp labels_test.cpp
  LIBS trackdyn_case)
# Fallback when the test is run outside CTest (CTest sets TRACKDYN_SOURCE_DIR).
target_compile_definitions(test_case PRIVATE TRACKDYN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
