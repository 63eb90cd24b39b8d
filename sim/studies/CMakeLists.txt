# Orbit tracks and truncation errors: used by the studies and by `magsim field --recommend-degree`.
add_library(magsim_orbit_sampling
  orbit_track.cpp
  truncation_error.cpp
)
target_include_directories(magsim_orbit_sampling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_orbit_sampling PUBLIC magsim_fieldmodels magsim_orbits magsim_dynamics)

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
)
# magsim_montecarlo: sensor_sweep summarises its seeds with mc::Describe (sim/montecarlo/statistics.hpp).
target_link_libraries(magsim_studies PUBLIC magsim_orbit_sampling magsim_outputs magsim_montecarlo CLI11::CLI11)
