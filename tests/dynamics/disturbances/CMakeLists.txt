# tests for dynamics/disturbances/ (suites named disturbances_* or dynamics_* so that ctest -R selects them)
magsim_add_test(dynamics_gravity_gradient_test gravity_gradient_test.cpp LIBS magsim_disturbances)
magsim_add_test(disturbances_surfaces_test surfaces_test.cpp LIBS magsim_disturbances)
magsim_add_test(disturbances_aerodynamic_torque_test aerodynamic_torque_test.cpp LIBS magsim_disturbances)
magsim_add_test(disturbances_srp_torque_test srp_torque_test.cpp LIBS magsim_disturbances)
magsim_add_test(disturbances_documented_examples_test documented_examples_test.cpp
                LIBS magsim_disturbances magsim_environment)
magsim_add_test(disturbances_surface_stages_test surface_stages_test.cpp LIBS magsim_disturbances magsim_environment)
