# control/allocation: the allocation methods and their registry.
add_library(magsim_allocation
  allocation.cpp
  allocator.cpp
  registry.cpp
)
target_include_directories(magsim_allocation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_allocation PUBLIC Eigen3::Eigen magsim_core magsim_control_laws)
