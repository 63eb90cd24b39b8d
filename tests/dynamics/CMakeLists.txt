# tests for dynamics/ (magsim_add_test). GoogleTest suites are named dynamics_* so that
# `ctest -R dynamics` selects them (gtest_discover_tests names CTest tests Suite.Test).
magsim_add_test(dynamics_quaternion_test quaternion_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_attitude_test attitude_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_orbit_test orbit_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_rigid_body_test rigid_body_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_gravity_gradient_test gravity_gradient_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_actuators_test actuators_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_rigid_body_allocation_test rigid_body_allocation_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_sgp4_verification_test sgp4_verification_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_keplerian_test keplerian_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_tle_test tle_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_orbit_shell_test orbit_shell_test.cpp LIBS magsim_dynamics)
