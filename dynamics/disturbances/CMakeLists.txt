# dynamics/disturbances: the environment torques on the plant, one stage per source, and their registry.
add_library(magsim_disturbances
  gravity_gradient.cpp
  registry.cpp
)
target_include_directories(magsim_disturbances PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_disturbances PUBLIC Eigen3::Eigen magsim_core)
