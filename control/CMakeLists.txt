# control: the control-law stage (filtered PD, paper Section 4.5; flight modes with B-dot and wheel
# unloading, issue 11), the allocation stage (paper Eq. 24, least squares, cross product), the B-dot
# gain, rod limits and the flight-mode sequencer
add_library(magsim_control
  pd_controller.cpp
  pd_attitude_law.cpp
  allocation.cpp
  allocator.cpp
  rod_limits.cpp
  bdot.cpp
  bdot_gain.cpp
  unloading.cpp
  unloading_lever.cpp
  mode_sequencer.cpp
  flight_modes.cpp
)
# Repo root on the include path: headers read "control/…".
target_include_directories(magsim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# magsim_dynamics: the unloading lever uses the plant's gravity-gradient torque and R_BO.
target_link_libraries(magsim_control PUBLIC Eigen3::Eigen magsim_dynamics)
