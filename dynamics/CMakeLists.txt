# dynamics: orbit, attitude kinematics, rigid body with a y reaction wheel, gravity gradient, actuators
add_library(magsim_dynamics
  attitude.cpp
  orbit.cpp
  tle.cpp
  sgp4.cpp
  keplerian.cpp
  orbit_propagator.cpp
  rigid_body.cpp
  rigid_body_batch.cpp
  gravity_gradient.cpp
  actuators.cpp
  actuator_stage.cpp
)
target_include_directories(magsim_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_dynamics PUBLIC Eigen3::Eigen Boost::boost magsim_fieldmodels)
