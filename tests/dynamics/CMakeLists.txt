# tests for dynamics/ (magsim_add_test). GoogleTest suites are named dynamics_* so that
# `ctest -R dynamics` selects them (gtest_discover_tests names CTest tests Suite.Test).
magsim_add_test(dynamics_rigid_body_test rigid_body_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_actuators_test actuators_test.cpp LIBS magsim_dynamics)
magsim_add_test(dynamics_rigid_body_allocation_test rigid_body_allocation_test.cpp LIBS magsim_dynamics)
add_subdirectory(disturbances)
