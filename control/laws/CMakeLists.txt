# control/laws: the control laws a flight mode can fly, their registry and the helpers they share:
# the paper's filtered PD, B-dot, wheel unloading; the quaternion (large-angle) feedback law with its
# reference attitudes, the magnetic-only projection and its averaged gain analysis, the momentum-bias
# laws and closed forms, and the exit predicates of an acquisition sequence (docs/control_laws.md).
add_library(magsim_control_laws
  pd_controller.cpp
  pd_attitude_law.cpp
  rod_limits.cpp
  bdot.cpp
  bdot_gain.cpp
  unloading.cpp
  unloading_lever.cpp
  bdot_law.cpp
  law_registry.cpp
  attitude_targets.cpp
  quaternion_pd.cpp
  magnetic_only.cpp
  momentum_bias.cpp
  acquisition_exit.cpp
  quaternion_attitude_law.cpp
  spin_up_law.cpp
  momentum_bias_law.cpp
)
target_include_directories(magsim_control_laws PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# magsim_dynamics: the unloading lever uses the plant's gravity-gradient torque.
target_link_libraries(magsim_control_laws PUBLIC Eigen3::Eigen magsim_core magsim_dynamics magsim_disturbances)
