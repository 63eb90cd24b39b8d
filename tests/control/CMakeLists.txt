# tests for control/ (magsim_add_test)
