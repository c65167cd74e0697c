# The Python package (python/, installed into .venv by the fixture trackdyn_python): pytest on files the solver
# writes (conftest.py runs tests/python/small.toml and a sweep of it with TRACKDYN), and on synthetic files only where
# a real one cannot show the case (older layouts, omitted datasets).
add_test(NAME python_reader COMMAND ${TRACKDYN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_reader PROPERTIES FIXTURES_REQUIRED trackdyn_python ENVIRONMENT
  "TRACKDYN=$<TARGET_FILE:trackdyn>;TRACKDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
trackdyn_label(fast python_reader)
