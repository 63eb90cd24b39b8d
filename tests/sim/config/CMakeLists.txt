# tests for sim/config/: the scenario loader, its echoes and the generated reference
magsim_add_test(scenario_config_test scenario_config_test.cpp LIBS magsim_cli)
magsim_add_test(scenario_echo_test scenario_echo_test.cpp LIBS magsim_cli)
