# control/modes: the flight-mode sequencer and the mode switch.
add_library(magsim_modes
  mode_sequencer.cpp
  flight_modes.cpp
)
target_include_directories(magsim_modes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_modes PUBLIC Eigen3::Eigen magsim_core magsim_control_laws)
