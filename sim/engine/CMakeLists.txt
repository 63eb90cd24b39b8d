# magsim_engine: The closed-loop engine: the scenario configuration, the per-step environment
# (orbit, Earth rotation, fields) and the K loops of stages (sensing, law, allocation, actuators,
# plant) with their metrics.
add_library(magsim_engine
  closed_loop.cpp
  field_source.cpp
  flight_mode_config.cpp
  loop_environment.cpp
  loop_flight_modes.cpp
  loop_metrics.cpp
  loop_stages.cpp
  orbit_source.cpp
  scenario_config.cpp
)
target_include_directories(magsim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_engine PUBLIC magsim_io magsim_fieldmodels magsim_orbits magsim_dynamics magsim_control magsim_sensors)
