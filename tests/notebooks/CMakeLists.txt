# The notebooks in scripts/notebooks, executed clean (a failing cell fails the test). Each runs the solver it needs
# itself (TRACKDYN) and writes its PNGs into the build tree. Every notebook listed is required.
foreach(nb 01_single_run 02_speed_usp_sweep)
  add_test(NAME notebook_${nb}
           COMMAND /usr/bin/jupyter nbconvert --to notebook --execute --ExecutePreprocessor.timeout=900
                   --output-dir ${CMAKE_CURRENT_BINARY_DIR}/executed ${PROJECT_SOURCE_DIR}/scripts/notebooks/${nb}.ipynb)
  set_tests_properties(notebook_${nb} PROPERTIES ENVIRONMENT
    "TRACKDYN=$<TARGET_FILE:trackdyn>;TRACKDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRACKDYN_FIGURES=${CMAKE_CURRENT_BINARY_DIR}/figures;PYDEVD_DISABLE_FILE_VALIDATION=1")
  trackdyn_label(verification notebook_${nb})
endforeach()
