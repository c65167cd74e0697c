# The notebooks in scripts/notebooks, executed clean (a failing cell fails the test) by the venv's Jupyter, whose
# kernel "python3" is the venv's interpreter (scripts/install_python.sh). Each runs the solver it needs itself
# (TRACKDYN) and writes its PNGs into the build tree. Every notebook listed is required.
foreach(nb 01_single_run 02_speed_usp_sweep)
  add_test(NAME notebook_${nb}
           COMMAND ${TRACKDYN_PYTHON} -m nbconvert --to notebook --execute --ExecutePreprocessor.timeout=900
                   --output-dir ${CMAKE_CURRENT_BINARY_DIR}/executed ${PROJECT_SOURCE_DIR}/scripts/notebooks/${nb}.ipynb)
  set_tests_properties(notebook_${nb} PROPERTIES ENVIRONMENT
    "TRACKDYN=$<TARGET_FILE:trackdyn>;TRACKDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRACKDYN_FIGURES=${CMAKE_CURRENT_BINARY_DIR}/figures;PYDEVD_DISABLE_FILE_VALIDATION=1")
  set_tests_properties(notebook_${nb} PROPERTIES FIXTURES_REQUIRED trackdyn_python)
  trackdyn_label(verification notebook_${nb})
endforeach()
# Notebook 01 pointed at another case's run file marks that case's voids and sections (read from the file).
add_test(NAME notebook_01_other_case
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/single_run_other_case.sh $<TARGET_FILE:trackdyn> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/other_case)
set_tests_properties(notebook_01_other_case PROPERTIES FIXTURES_REQUIRED trackdyn_python)
trackdyn_label(verification notebook_01_other_case)
