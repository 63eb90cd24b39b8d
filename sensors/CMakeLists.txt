# sensors: what the flight software of a loop measures (magnetometer, attitude knowledge)
add_library(magsim_sensors
  magnetometer.cpp
  attitude_knowledge.cpp
  loop_sensors.cpp
)
target_include_directories(magsim_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_sensors PUBLIC Eigen3::Eigen magsim_core)
