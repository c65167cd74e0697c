# Verification tests of the coupled solver (rails, sleepers, supports, vehicle, contact) against independent
# references: a static FE rail, closed-form beams on elastic foundations, energy balance, symmetry, the
# loss-of-contact threshold and measured convergence order.
trackdyn_add_test(test_sim
  SOURCES
    test_statics.cpp
    test_energy.cpp
    test_symmetry.cpp
    test_contact_loss.cpp
    test_hanging.cpp test_filter.cpp
    test_train_contact.cpp test_sizes.cpp
  LIBS trackdyn_core
)

# Further verification programs, one source file each (a program whose file is absent is skipped).
foreach(prog test_moving_fe test_static_analysis test_integrators test_receptance test_rhs_alloc test_bad_runs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${prog}.cpp)
    trackdyn_add_test(${prog} SOURCES ${prog}.cpp LIBS trackdyn_core)
  endif()
endforeach()
