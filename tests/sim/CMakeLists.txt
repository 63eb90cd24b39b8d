# tests for sim/ (magsim_add_test)
magsim_add_test(field_cli_test field_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(field_cli_test magsim)  # runs the built binary
magsim_add_test(run_cli_test run_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(run_cli_test magsim)
magsim_add_test(scenario_config_test scenario_config_test.cpp LIBS magsim_cli)
magsim_add_test(general_format_test general_format_test.cpp LIBS magsim_cli)
magsim_add_test(progress_test progress_test.cpp LIBS magsim_cli)
magsim_add_test(interrupt_test interrupt_test.cpp LIBS magsim_cli)
add_dependencies(interrupt_test magsim)  # runs the built binary
magsim_add_test(closed_loop_test closed_loop_test.cpp LIBS magsim_cli)
magsim_add_test(montecarlo_test montecarlo_test.cpp LIBS magsim_montecarlo)
add_dependencies(montecarlo_test magsim)  # one case runs the built binary
magsim_add_test(studies_test studies_test.cpp LIBS magsim_studies magsim_cli)
if(MAGSIM_WITH_MPI)  # the 2-rank campaign equals the single-process one (mpirun from OpenMPI)
  add_test(NAME montecarlo_mpi_two_ranks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mc_mpi_test.sh $<TARGET_FILE:magsim>
           ${MPIEXEC_EXECUTABLE} ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mc_mpi_test)
endif()
# scripts/plot_run.py, where Debian's python3-matplotlib is installed (scripts/packages.txt)
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE MAGSIM_NO_MATPLOTLIB
                OUTPUT_QUIET ERROR_QUIET)
if(MAGSIM_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot_run_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.sh $<TARGET_FILE:magsim>
           ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_run_test)
else()
  message(STATUS "python3-matplotlib not found: the plot_run_script test is skipped")
endif()
magsim_add_test(flight_modes_test flight_modes_test.cpp LIBS magsim_cli)
magsim_add_test(orbit_cli_test orbit_cli_test.cpp LIBS magsim_fieldmodels)
add_dependencies(orbit_cli_test magsim)  # runs the built binary
magsim_add_test(output_directory_test output_directory_test.cpp LIBS magsim_cli)
add_dependencies(output_directory_test magsim)  # the kill and signal cases run the built binary
# issue 13 classes 1-6: hostile inputs give located messages and exit status 2 (runs the binary too)
magsim_add_test(input_validation_test input_validation_test.cpp LIBS magsim_montecarlo)
add_dependencies(input_validation_test magsim)
magsim_add_test(sensors_loop_test sensors_loop_test.cpp LIBS magsim_cli)
magsim_add_test(sensor_sweep_study_test sensor_sweep_study_test.cpp LIBS magsim_studies)
add_dependencies(sensor_sweep_study_test magsim)  # the bad-key cases run the built binary
magsim_add_test(scenario_echo_test scenario_echo_test.cpp LIBS magsim_cli)
# hostile configurations, input files, output paths and signals: one suite per class (runs the binary)
magsim_add_test(hardening_test hardening_test.cpp LIBS magsim_montecarlo)
add_dependencies(hardening_test magsim)
