# tests for sensors/ (suites named sensors_* so that `ctest -R sensors` selects them)
magsim_add_test(sensors_magnetometer_test magnetometer_test.cpp LIBS magsim_sensors)
magsim_add_test(sensors_attitude_knowledge_test attitude_knowledge_test.cpp LIBS magsim_sensors)
