# tests for estimation/ (suites named estimation_* so that `ctest -R estimation` selects them)
magsim_add_test(estimation_triad_test triad_test.cpp LIBS magsim_estimation)
magsim_add_test(estimation_quest_test quest_test.cpp LIBS magsim_estimation)
magsim_add_test(estimation_mekf_test mekf_test.cpp LIBS magsim_estimation magsim_sensors)
