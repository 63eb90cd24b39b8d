# magsim_engine: the closed-loop engine — the per-step environment (orbit, Earth rotation, fields),
# the loops of stages built from the registries, their log columns and metrics, and the step loop.
add_library(magsim_engine
  closed_loop.cpp
  log_layout.cpp
  loop.cpp
  loop_builder.cpp
  loop_environment.cpp
  loop_metrics.cpp
)
target_include_directories(magsim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_engine PUBLIC magsim_config magsim_io magsim_fieldmodels magsim_orbits magsim_environment
                                           magsim_dynamics magsim_disturbances magsim_control magsim_sensors magsim_estimation)
