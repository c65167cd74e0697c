# Issue 9, findings 2, 3 and 10 (included by CMakeLists.txt; td = the trackdyn program).
set(transition ${PROJECT_SOURCE_DIR}/cases/transition.toml)

# Inputs that size the model are bounded before anything is allocated: each exits 1 within seconds, naming the
# key (before: a hang in FreeFreeBeam::count_below, std::bad_alloc, or gigabytes and minutes).
function(trackdyn_limit_test name set regex)
  add_test(NAME cli_limit_${name} COMMAND sh -c "\"$0\" check \"$1\" --set \"$2\" 2>&1; echo \"exit status $?\""
           ${td} ${transition} "${set}")
  set_tests_properties(cli_limit_${name} PROPERTIES TIMEOUT 10 PASS_REGULAR_EXPRESSION "${regex}.*exit status 1\n")
endfunction()
trackdyn_limit_test(rail_1mhz "rail.max_frequency=1 MHz" "rail.max_frequency: expected in \\(0, 20000\\] Hz, got 1e\\+06")
trackdyn_limit_test(rail_100khz "rail.max_frequency=100 kHz" "rail.max_frequency: expected in \\(0, 20000\\] Hz")
trackdyn_limit_test(sleeper_1mhz "sleeper.max_frequency=1 MHz" "sleeper.max_frequency: expected in \\(0, 20000\\] Hz")
trackdyn_limit_test(bed_points_10000 "sleeper.bed_points=10000" "sleeper.bed_points: expected an integer in 1..1000, got 10000")
# ASan reserves terabytes of address space for its shadow memory, so an address-space limit cannot be tested under
# a sanitizer build.
if(NOT TRACKDYN_SANITIZE)
# Within the hard bounds but too big for the memory this process may take (an address-space limit of 3 GB):
# the estimate names the key and the parts.
add_test(NAME cli_limit_memory COMMAND sh -c
         "ulimit -v 3000000; \"$0\" check \"$1\" --set sleeper.bed_points=1000 2>&1; echo \"exit status $?\""
         ${td} ${transition})
set_tests_properties(cli_limit_memory PROPERTIES TIMEOUT 10 PASS_REGULAR_EXPRESSION
  "sleeper.bed_points: the model would need about [0-9.]+ GB of memory \\(.*static Jacobian.*more than the [0-9.]+ [MG]B available.*exit status 1\n")
endif()
# The run file must fit the space for it (a 1 MB file-size limit here): refused before the file is created.
add_test(NAME cli_limit_output COMMAND sh -c
         "rm -f \"$2\"; ulimit -f 2000; \"$0\" run \"$1\" -o \"$2\" 2>&1; echo \"exit status $?\"; ls \"$2\" 2>&1"
         ${td} ${transition} ${CMAKE_CURRENT_BINARY_DIR}/limit_output.h5)
set_tests_properties(cli_limit_output PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "file error: the run file .*limit_output.h5 would take up to about [0-9.]+ MB \\([0-9.e+]+ samples, uncompressed\\), more than the [0-9.]+ MB free there: free some space, or lower simulation.output_rate\nexit status 3\nls: cannot access")
# `check` prints the estimates.
add_test(NAME cli_check_size COMMAND ${td} check ${transition})
set_tests_properties(cli_check_size PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "Size estimate: [0-9]+ modes per rail \\([0-9]+ computed\\), [0-9]+ state values. memory about [0-9]+ MB \\(rail mode table [0-9]+ MB, static Jacobian [0-9]+ MB, model and workspace [0-9]+ MB, summary series [0-9]+ MB\\) of [0-9]+ MB available. run file about [0-9]+ MB for [0-9]+ samples")

# A wheelset that never enters the summary window (a shortened run): its extremes are missing (nan) with a
# warning, in the table and the file (/summary/in_window = 0), never +-inf; `check` says so beforehand.
add_test(NAME cli_window_check COMMAND ${td} check ${transition} --set "simulation.end=28 m")
set_tests_properties(cli_window_check PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "Summary window: 29 .. 28 m.*\nwarning: wheelset\\(s\\) 1, 2, 3, 4 never enter the summary window")
# end = 29.5 m: the auto window [start + 3 m, end] = [29, 29.5] m holds wheelset 1 only.
add_test(NAME cli_window_run COMMAND sh -c
         "\"$0\" run \"$1\" --set \"simulation.end=29.5 m\" -o \"$2\" 2>\"$2.err\" && cat \"$2.err\" && /usr/bin/python3 \"$3\" \"$2\""
         ${td} ${transition} ${CMAKE_CURRENT_BINARY_DIR}/window_missing.h5 ${CMAKE_CURRENT_SOURCE_DIR}/check_window.py)
set_tests_properties(cli_window_run PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "       1  right +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+\n       2   left +[0-9.]+ +nan +nan +nan +nan +nan\n.*warning: wheelset\\(s\\) 2, 3, 4 never entered the summary window \\[29, 29.5\\] m.*check_window: ok, missing wheelsets \\[2, 3, 4\\]")

# A wheel flat that does not fit on its wheel is an input error naming the key.
add_test(NAME cli_wheel_flat_too_long COMMAND sh -c
         "\"$0\" check \"$1\" --set \"wheel_defect=[{wheelset = 1, length = \\\"2 m\\\", depth = \\\"0.3 mm\\\"}]\" 2>&1; echo \"exit status $?\""
         ${td} ${transition})
set_tests_properties(cli_wheel_flat_too_long PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "wheel_defect\\[1\\]\\.length: expected in \\(0, 0.92\\) m \\(the diameter 2 R, a sharp flat is a chord of a wheel of radius R = 0.46 m\\), got 2 m.*exit status 1\n")
