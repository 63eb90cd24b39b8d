# sensors: what the flight software of a loop measures — the sensor models (magnetometer, attitude
# knowledge, gyro, sun sensors), when a sensor with its own period samples, their stages and the
# registry of sensors; the suite that reports the truth for every ideal sensor.
add_library(magsim_sensors
  magnetometer.cpp
  attitude_knowledge.cpp
  gyro.cpp
  sun_sensor.cpp
  sun_sensor_stage.cpp
  sensor_registry.cpp
  sensor_suite.cpp
)
target_include_directories(magsim_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_sensors PUBLIC Eigen3::Eigen magsim_core)
