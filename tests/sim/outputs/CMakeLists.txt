# tests for sim/outputs/ and the run plot script
# scripts/plot_run.py, where Debian's python3-matplotlib is installed (scripts/packages.txt)
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib" RESULT_VARIABLE MAGSIM_NO_MATPLOTLIB
                OUTPUT_QUIET ERROR_QUIET)
if(MAGSIM_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot_run_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.sh $<TARGET_FILE:magsim>
           ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_run_test)
else()
  message(STATUS "python3-matplotlib not found: the plot_run_script test is skipped")
endif()
