# Regression tests of the bundled published studies (cases/studies/, scripts/studies/): one reduced run of each
# study through core::run_case, its summary numbers pinned to the values measured when VALIDATION.md's study
# sections were written. They run the case files themselves, so an edit to a case or to the solver that moves a
# study's result fails here rather than silently.
trackdyn_add_test(test_studies SOURCES test_studies.cpp LIBS trackdyn_core TIERS verification)
include(${CMAKE_CURRENT_SOURCE_DIR}/studies_3_5.cmake)
