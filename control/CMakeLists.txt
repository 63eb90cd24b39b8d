# control: the control-law stage (filtered PD, paper Section 4.5) and the allocation stage (paper
# Eq. 24, least squares, cross product)
add_library(magsim_control
  pd_controller.cpp
  pd_attitude_law.cpp
  allocation.cpp
  allocator.cpp
)
# Repo root on the include path: headers read "control/…"; fieldmodels/input_error.hpp and
# dynamics/attitude.hpp's WrapPi are header-only.
target_include_directories(magsim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_control PUBLIC Eigen3::Eigen)
