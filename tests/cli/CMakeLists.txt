# Command-line tests: exit codes and messages of the `trackdyn` program on bundled and broken cases.
set(td $<TARGET_FILE:trackdyn>)
add_test(NAME cli_modes_json COMMAND ${td} modes ${PROJECT_SOURCE_DIR}/cases/transition.toml --json)
set_tests_properties(cli_modes_json PROPERTIES PASS_REGULAR_EXPRESSION "\"units\": \"Hz\"")
add_test(NAME cli_check_transition COMMAND ${td} check ${PROJECT_SOURCE_DIR}/cases/transition.toml)
set_tests_properties(cli_check_transition PROPERTIES
  PASS_REGULAR_EXPRESSION "void at sleeper 58: clearance 1 mm under self-weight")
# Bad input: exit status 1 (exactly: the shell prints the status) with the key in the message.
add_test(NAME cli_bad_input_exit_1 COMMAND sh -c
         "\"$0\" check \"$1\" --set \"section.bridge.pad.stiffness=-1 kN/mm\" 2>&1; echo \"exit status $?\""
         ${td} ${PROJECT_SOURCE_DIR}/cases/transition.toml)
set_tests_properties(cli_bad_input_exit_1 PROPERTIES PASS_REGULAR_EXPRESSION "\nexit status 1\n")
add_test(NAME cli_bad_input_message COMMAND ${td} check ${PROJECT_SOURCE_DIR}/cases/transition.toml
         --set "section.bridge.pad.stiffness=-1 kN/mm")
set_tests_properties(cli_bad_input_message PROPERTIES
  PASS_REGULAR_EXPRESSION "section.bridge.pad.stiffness: expected")
add_test(NAME cli_unknown_command COMMAND sh -c "\"$0\" frobnicate x.toml 2>&1; echo \"exit status $?\"" ${td})
set_tests_properties(cli_unknown_command PROPERTIES PASS_REGULAR_EXPRESSION
  "unknown command 'frobnicate'.*\nexit status 1\n")
# `trackdyn receptance` (issue 3): a short frequency range on the bundled case, the table and the HDF5 file; a bad
# --x exits with status 1 and says why.
add_test(NAME cli_receptance_transition COMMAND ${td} receptance ${PROJECT_SOURCE_DIR}/cases/transition.toml
         --x 24.3 m --f 50:70:10 -o ${CMAKE_CURRENT_BINARY_DIR}/receptance_transition.h5)
set_tests_properties(cli_receptance_transition PROPERTIES PASS_REGULAR_EXPRESSION
  "both rails in phase\\), 3 frequencies.*60 bed point\\(s\\) open.*\n +70 +[0-9.]+e-0[89] +-?[0-9.]+ .*Wrote ")
add_test(NAME cli_receptance_bad_x COMMAND sh -c
         "\"$0\" receptance \"$1\" --x 100 m --f 50:60:10 2>&1; echo \"exit status $?\""
         ${td} ${PROJECT_SOURCE_DIR}/cases/transition.toml)
set_tests_properties(cli_receptance_bad_x PROPERTIES PASS_REGULAR_EXPRESSION
  "x = 100 m is not on the rail: expected 0 \\.\\. 60 m\nexit status 1")
add_test(NAME cli_receptance_bad_x_unit COMMAND sh -c
         "\"$0\" receptance \"$1\" --x 3 kg 2>&1; echo \"exit status $?\""
         ${td} ${PROJECT_SOURCE_DIR}/cases/transition.toml)
set_tests_properties(cli_receptance_bad_x_unit PROPERTIES PASS_REGULAR_EXPRESSION
  "--x: expected a length \\[m\\], got \"3 kg\".*exit status 1")
# check prints the static track stiffness of every section, within a band of a Winkler-beam hand estimate
# and a positive run-time estimate (check_stiffness.py). Debian's interpreter: the python3 on PATH may lack packages.
add_test(NAME cli_check_stiffness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stiffness.py ${td}
                                          ${PROJECT_SOURCE_DIR}/cases/transition.toml)
set_tests_properties(cli_check_stiffness PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

get_property(cli_tests DIRECTORY PROPERTY TESTS)
trackdyn_label(fast ${cli_tests})
