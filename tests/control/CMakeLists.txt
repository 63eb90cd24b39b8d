# tests for control/ (magsim_add_test), one folder per library. GoogleTest suites are named control_*
# so that `ctest -R control` selects them (gtest_discover_tests names CTest tests Suite.Test).
add_subdirectory(laws)
add_subdirectory(allocation)
add_subdirectory(modes)
