# tests for sim/ (magsim_add_test), one folder per library of sim/.
# The plot scripts' cases (outputs/, montecarlo/) need Debian's python3-matplotlib (scripts/packages.txt).
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE MAGSIM_NO_MATPLOTLIB
                OUTPUT_QUIET ERROR_QUIET)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(outputs)
add_subdirectory(studies)
add_subdirectory(montecarlo)
add_subdirectory(cli)
