# tests for sim/cli/: the subcommands as a user runs them (most run the built binary)
magsim_add_test(field_cli_test field_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(field_cli_test magsim)
magsim_add_test(run_cli_test run_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(run_cli_test magsim)
magsim_add_test(orbit_cli_test orbit_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(orbit_cli_test magsim)
# hostile inputs give located messages and exit status 2
magsim_add_test(input_validation_test input_validation_test.cpp LIBS magsim_montecarlo)
add_dependencies(input_validation_test magsim)
# hostile configurations, input files, output paths and signals: one suite per class
magsim_add_test(hardening_test hardening_test.cpp LIBS magsim_montecarlo)
add_dependencies(hardening_test magsim)
