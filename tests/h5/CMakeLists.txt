trackdyn_add_test(test_h5 SOURCES h5_writer_test.cpp LIBS trackdyn_h5 ${HDF5_HL_LIBRARIES})
# Files written by the solver open in xarray group by group, with units UDUNITS-2 and pint read (issue 20).
add_test(NAME h5_self_describing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/self_describing.sh $<TARGET_FILE:trackdyn>
                                         ${PROJECT_SOURCE_DIR})
trackdyn_label(verification h5_self_describing)
add_test(NAME h5_output_selection COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_selection.sh $<TARGET_FILE:trackdyn>
                                          ${PROJECT_SOURCE_DIR})
trackdyn_label(verification h5_output_selection)
