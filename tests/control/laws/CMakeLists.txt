# tests for control/laws/ (suites named control_* so that `ctest -R control` selects them). The plant
# (magsim_dynamics), the orbit frames (magsim_orbits) and the paper's allocation (magsim_control) are
# the independent side of the closed-loop tests, never used by the laws.
magsim_add_test(control_pd_controller_test pd_controller_test.cpp LIBS magsim_control_laws)
magsim_add_test(control_pd_step_response_test pd_step_response_test.cpp LIBS magsim_control_laws magsim_dynamics)
magsim_add_test(control_bdot_test bdot_test.cpp LIBS magsim_control_laws magsim_dynamics)
magsim_add_test(control_bdot_gain_test bdot_gain_test.cpp LIBS magsim_control_laws)
magsim_add_test(control_unloading_test unloading_test.cpp LIBS magsim_control magsim_dynamics)
magsim_add_test(control_laws_targets_test attitude_targets_test.cpp LIBS magsim_control_laws magsim_orbits)
magsim_add_test(control_laws_quaternion_pd_test quaternion_pd_test.cpp
                LIBS magsim_control_laws magsim_dynamics magsim_orbits)
magsim_add_test(control_laws_magnetic_only_test magnetic_only_test.cpp
                LIBS magsim_control_laws magsim_dynamics magsim_orbits)
magsim_add_test(control_laws_momentum_bias_test momentum_bias_test.cpp
                LIBS magsim_control_laws magsim_control magsim_dynamics magsim_orbits)
magsim_add_test(control_laws_acquisition_exit_test acquisition_exit_test.cpp LIBS magsim_control_laws)
magsim_add_test(control_laws_momentum_bias_stages_test momentum_bias_laws_test.cpp LIBS magsim_control_laws)
