# `magsim study`: the papers' studies (configs/studies/*.yaml, docs/studies.md).
add_library(magsim_studies
  study_output.cpp
  study_config.cpp
  study_registry.cpp
  study_command.cpp
  table2_verification.cpp
  models_along_orbit.cpp
  inclination_sweep.cpp
  altitude_sweep.cpp
  altitude_inclination.cpp
  linear_vs_nonlinear.cpp
  maneuver.cpp
  truncation.cpp
  degree_cost.cpp
  detumble_gain.cpp
  sensor_sweep.cpp
  parallel_runs.cpp
  model_grid.cpp
  degree_penalty.cpp
  determination_vs_model.cpp
)
# magsim_montecarlo: sensor_sweep summarises its seeds with mc::Describe (sim/montecarlo/statistics.hpp).
target_link_libraries(magsim_studies PUBLIC magsim_environment magsim_outputs magsim_montecarlo CLI11::CLI11)
