# tests for sim/ (magsim_add_test)
