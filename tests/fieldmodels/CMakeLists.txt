# tests for fieldmodels/ (magsim_add_test)
