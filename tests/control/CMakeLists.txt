# tests for control/ (magsim_add_test). GoogleTest suites are named control_* so that
# `ctest -R control` selects them (gtest_discover_tests names CTest tests Suite.Test).
magsim_add_test(control_pd_controller_test pd_controller_test.cpp LIBS magsim_control)
magsim_add_test(control_pd_step_response_test pd_step_response_test.cpp LIBS magsim_control magsim_dynamics)
magsim_add_test(control_allocation_test allocation_test.cpp LIBS magsim_control magsim_dynamics)
