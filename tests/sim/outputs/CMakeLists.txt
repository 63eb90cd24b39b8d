# tests for sim/outputs/ and the run plot script
# scripts/plot_run.py, where Debian's python3-matplotlib is installed (MAGSIM_NO_MATPLOTLIB: ../CMakeLists.txt)
if(MAGSIM_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot_run_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.sh $<TARGET_FILE:magsim>
           ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_run_test)
else()
  message(STATUS "python3-matplotlib not found: the plot_run_script test is skipped")
endif()
# scripts/compare_results.py (what scripts/check_results.sh compares with; it shares plot_mc.py's quantile)
if(MAGSIM_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME compare_results_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_results_test.sh $<TARGET_FILE:magsim>
           ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/compare_results_test)
endif()
