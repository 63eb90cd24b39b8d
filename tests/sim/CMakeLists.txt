# tests for sim/ (magsim_add_test)
magsim_add_test(field_cli_test field_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(field_cli_test magsim)  # runs the built binary
magsim_add_test(scenario_config_test scenario_config_test.cpp LIBS magsim_sim)
magsim_add_test(closed_loop_test closed_loop_test.cpp LIBS magsim_sim)
magsim_add_test(studies_test studies_test.cpp LIBS magsim_studies)
