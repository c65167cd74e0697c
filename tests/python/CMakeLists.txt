# The Python post-processing package (scripts/trackdyn) against files in the layout of docs/outputs.md. Debian's interpreter:
# the one on PATH may lack numpy and h5py.
add_test(NAME python_reader COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_reader PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/scripts;PYTHONDONTWRITEBYTECODE=1")
trackdyn_label(fast python_reader)
