# The repository's own documentation (docs/).

# No tracked file cites the old contract or a path outside the repository.
add_test(NAME docs_no_spec_refs
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_spec_refs.cmake)
trackdyn_label(fast docs_no_spec_refs)

# docs/tutorial.md from an empty folder: its files written, its commands run (a case, check, run, plot_run.py, a
# 2 x 2 sweep shortened with --set, plot_sweep.py, notebook 02 on the sweep). About 40 s of CPU.
add_test(NAME docs_tutorial
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_test.py ${PROJECT_SOURCE_DIR}/docs/tutorial.md
                 $<TARGET_FILE:trackdyn> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tutorial)
set_tests_properties(docs_tutorial PROPERTIES FIXTURES_REQUIRED trackdyn_python)
trackdyn_label(verification docs_tutorial)

# README.md's and docs/'s relative links and anchors resolve; the README's figures are small PNGs.
add_test(NAME docs_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/links_test.py ${PROJECT_SOURCE_DIR})
trackdyn_label(fast docs_links)
