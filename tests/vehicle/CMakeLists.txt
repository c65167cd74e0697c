trackdyn_add_test(test_vehicle SOURCES allocation_counter.cpp vehicle_model_test.cpp builders_test.cpp statics_test.cpp dynamics_test.cpp LIBS trackdyn_vehicle
                  TIERS fast verification)
