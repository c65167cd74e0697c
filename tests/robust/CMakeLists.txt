# Robust runs and sweeps (issue 9): the exit statuses, atomic outputs (NAME.part renamed when closed), case_hash over
# table contents, the build-time version, duplicate sweep cases, interrupted sweep children, the per-case lock and a
# child that dies with its sweep; and, labelled `verification`, a full disk and a read-only output folder. The 50-kill
# soak is scripts/soak.sh (slow tier).
trackdyn_add_test(robust_test SOURCES robust_test.cpp LIBS trackdyn_sweep)
target_include_directories(robust_test PRIVATE ${PROJECT_SOURCE_DIR}/app)

set(td $<TARGET_FILE:trackdyn>)
foreach(t run_output sweep_cases sweep_signals version)
  add_test(NAME robust_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${td} ${PROJECT_SOURCE_DIR})
  set_tests_properties(robust_${t} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "fast;robust")
endforeach()
set_tests_properties(robust_sweep_signals PROPERTIES FIXTURES_REQUIRED trackdyn_python)  # sweep_check.py
# Full disk (ulimit -f) and a read-only folder (an unprivileged user): exit 3, a clear message, nothing complete;
# exit 77 (skipped, with a "SKIP: ..." line) where the machine does not allow the setup.
foreach(mode full-disk read-only)
  add_test(NAME robust_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_errors.sh ${td} ${PROJECT_SOURCE_DIR} ${mode})
  set_tests_properties(robust_${mode} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "verification;robust")
endforeach()
