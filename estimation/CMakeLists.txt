# estimation: the attitude estimators of a loop's flight software and their registry, and the
# attitude-determination numerics they are built from: TRIAD, q-method, QUEST from vector pairs and
# the multiplicative EKF with gyro bias (docs/estimation.md).
add_library(magsim_estimation
  estimator_registry.cpp
  vector_estimators.cpp
  vector_observation.cpp
  triad.cpp
  quest.cpp
  mekf.cpp
)
target_include_directories(magsim_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_estimation PUBLIC Eigen3::Eigen magsim_core magsim_sensors)
