# tests for sim/engine/: each stage of a loop, and the closed loop with flight modes and sensors
magsim_add_test(loop_stages_test loop_stages_test.cpp LIBS magsim_engine)
magsim_add_test(loop_metrics_test loop_metrics_test.cpp LIBS magsim_engine)
magsim_add_test(closed_loop_test closed_loop_test.cpp LIBS magsim_cli)
magsim_add_test(flight_modes_test flight_modes_test.cpp LIBS magsim_cli)
magsim_add_test(sensors_loop_test sensors_loop_test.cpp LIBS magsim_cli)
magsim_add_test(disturbances_loop_test disturbances_loop_test.cpp LIBS magsim_cli)
magsim_add_test(determination_loop_test determination_loop_test.cpp LIBS magsim_cli)
magsim_add_test(pointing_loop_test pointing_loop_test.cpp LIBS magsim_cli)
