# Regression pins of studies 3-5 (VALIDATION.md "Study 3", "Study 4", "Study 5"): one reduced run of each
# bundled study through the `trackdyn` binary, summary numbers compared with the values measured when the
# sections were written (1e-6 relative; re-pinned 2026-12-17 for the default Hertz Poisson ratio E / (2 G) - 1, which
# moved them by up to 6.5e-6), plus a physics check of each that does not depend on the pinned digits.
# Included from tests/studies/CMakeLists.txt. Debian's interpreter: the python3 on PATH may lack numpy and h5py.
foreach(study azizi gorai supertrack)
  add_test(NAME study_${study}_regression
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/${study}_regression.py $<TARGET_FILE:trackdyn>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(study_${study}_regression PROPERTIES LABELS studies ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  trackdyn_label(verification study_${study}_regression)
endforeach()
