add_library(magsim_sim
  atomic_file.cpp
  json_writer.cpp
  yaml_reader.cpp
  field_command.cpp
  scenario_config.cpp
  flight_mode_config.cpp
  field_source.cpp
  orbit_source.cpp
  loop_environment.cpp
  loop_metrics.cpp
  loop_stages.cpp
  loop_flight_modes.cpp
  closed_loop.cpp
  general_format.cpp
  run_outputs.cpp
  async_loop_logs.cpp
  thread_placement.cpp
  progress.cpp
  interrupt.cpp
  signal_cleanup.cpp
  output_directory.cpp
  run_writer.cpp
  run_command.cpp
  orbit_command.cpp
)
target_include_directories(magsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_sim PUBLIC magsim_fieldmodels magsim_dynamics magsim_control magsim_sensors CLI11::CLI11 yaml-cpp)

add_executable(magsim main.cpp)
target_link_libraries(magsim PRIVATE magsim_sim)
# The binary finds its data at <dir of the executable>/../share/magsim/data (fieldmodels/model_catalog.hpp),
# so these two destinations must stay "bin" and "share/magsim/data" (see the top-level install rules).
install(TARGETS magsim RUNTIME DESTINATION bin)

add_subdirectory(studies)
target_link_libraries(magsim_sim PUBLIC magsim_orbit_sampling)  # field --recommend-degree
target_link_libraries(magsim PRIVATE magsim_studies)
add_subdirectory(montecarlo)
target_link_libraries(magsim PRIVATE magsim_montecarlo)
