# tests for sim/studies/
magsim_add_test(studies_test studies_test.cpp LIBS magsim_studies magsim_cli)
magsim_add_test(sensor_sweep_study_test sensor_sweep_study_test.cpp LIBS magsim_studies)
add_dependencies(sensor_sweep_study_test magsim)  # the bad-key cases run the built binary
magsim_add_test(model_grid_study_test model_grid_study_test.cpp LIBS magsim_studies)
add_dependencies(model_grid_study_test magsim)  # the bad-key cases run the built binary
