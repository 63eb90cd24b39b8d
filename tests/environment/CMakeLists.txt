# tests for environment/ (suites named environment_* so that `ctest -R environment` selects them)
magsim_add_test(environment_sun_test sun_test.cpp LIBS magsim_environment)
magsim_add_test(environment_sun_track_test sun_track_test.cpp LIBS magsim_environment)
magsim_add_test(environment_shadow_test shadow_test.cpp LIBS magsim_environment magsim_orbits)
magsim_add_test(environment_geodetic_height_test geodetic_height_test.cpp LIBS magsim_environment
                GeographicLib::GeographicLib)
magsim_add_test(environment_atmosphere_test atmosphere_test.cpp LIBS magsim_environment)
