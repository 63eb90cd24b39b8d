# dynamics/disturbances: the environment torques on the plant, one stage per source, and their
# registry; the facet model with the aerodynamic and solar-radiation loads on it (docs/environment.md).
add_library(magsim_disturbances
  gravity_gradient.cpp
  registry.cpp
  surfaces.cpp
  aerodynamic_torque.cpp
  srp_torque.cpp
  surfaces_config.cpp
  aerodynamic_disturbance.cpp
  solar_radiation_disturbance.cpp
)
target_include_directories(magsim_disturbances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_disturbances PUBLIC Eigen3::Eigen magsim_core magsim_environment)
