# tests for dynamics/ (magsim_add_test)
