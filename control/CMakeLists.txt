# control: the flight software's control stages, one library per folder:
#   laws/        control laws (the paper's filtered PD, B-dot, wheel unloading) and their gains
#   allocation/  torque demand → rod dipoles and wheel torque (paper Eq. 24, least squares, cross product)
#   modes/       which law flies when (mode sequencer, the flight-mode switch)
# magsim_control links all three for the engine.
add_subdirectory(laws)
add_subdirectory(allocation)
add_subdirectory(modes)
add_library(magsim_control INTERFACE)
target_link_libraries(magsim_control INTERFACE magsim_control_laws magsim_allocation magsim_modes)
