# magsim_montecarlo: `magsim mc` campaigns (docs/montecarlo.md). The MPI runner is compiled only
# with -DMAGSIM_WITH_MPI=ON.
add_library(magsim_montecarlo
  campaign_spec.cpp
  sampling.cpp
  run_row.cpp
  journal.cpp
  statistics.cpp
  campaign_outputs.cpp
  campaign.cpp
  merge.cpp
  mc_command.cpp
)
target_link_libraries(magsim_montecarlo PUBLIC magsim_outputs CLI11::CLI11)
if(MAGSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(magsim_montecarlo PRIVATE mpi_runner.cpp)
  target_compile_definitions(magsim_montecarlo PRIVATE MAGSIM_WITH_MPI)
  target_link_libraries(magsim_montecarlo PRIVATE MPI::MPI_CXX)
endif()
