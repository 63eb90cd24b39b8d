# tests for sim/montecarlo/
magsim_add_test(montecarlo_test montecarlo_test.cpp LIBS magsim_montecarlo)
add_dependencies(montecarlo_test magsim)  # one case runs the built binary
if(MAGSIM_WITH_MPI)  # the 2-rank campaign equals the single-process one (mpirun from OpenMPI)
  add_test(NAME montecarlo_mpi_two_ranks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mc_mpi_test.sh $<TARGET_FILE:magsim>
           ${MPIEXEC_EXECUTABLE} ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mc_mpi_test)
endif()
# scripts/plot_mc.py on several campaigns, where python3-matplotlib is installed (../CMakeLists.txt)
if(MAGSIM_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME plot_mc_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_mc_test.sh $<TARGET_FILE:magsim>
           ${MAGSIM_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_mc_test)
endif()
