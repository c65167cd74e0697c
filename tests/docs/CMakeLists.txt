# The repository's own documentation (docs/).

# No tracked file cites the old contract or a path outside the repository.
add_test(NAME docs_no_spec_refs
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_spec_refs.cmake)
trackdyn_label(fast docs_no_spec_refs)
