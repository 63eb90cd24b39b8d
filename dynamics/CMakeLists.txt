# dynamics: the plant — rigid body with a y reaction wheel (RK4), actuators, mass properties;
# disturbances/ (its own library) the environment torques.
add_subdirectory(disturbances)
add_library(magsim_dynamics
  rigid_body.cpp
  rigid_body_batch.cpp
  actuators.cpp
  actuator_stage.cpp
  spacecraft_config.cpp
)
target_include_directories(magsim_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_dynamics PUBLIC Eigen3::Eigen Boost::boost magsim_core)
