# control: filtered PD law (paper Section 4.5), actuator allocation (paper Eq. 24, least squares),
# B-dot laws and their gain, wheel unloading, rod limits and the flight-mode sequencer (issue 11)
add_library(magsim_control
  pd_controller.cpp
  allocation.cpp
  rod_limits.cpp
  bdot.cpp
  bdot_gain.cpp
  unloading.cpp
  mode_sequencer.cpp
  flight_modes.cpp
)
# Repo root on the include path: headers read "control/…"; fieldmodels/input_error.hpp is header-only.
target_include_directories(magsim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_control PUBLIC Eigen3::Eigen)
