# core: what every other library shares and nothing else — physical constants and units, the input
# error type and the always-on check, UTC time and decimal years, rotations (elementary rotations,
# the quaternion convention, 3-2-1 Euler angles, rotation vectors, the cross-product matrix), the
# seeded random streams and the range checks of configuration structs.
add_library(magsim_core
  time.cpp
  input_file.cpp
  attitude.cpp
  random_stream.cpp
  schema.cpp
  range_check.cpp
  sincos_block.cpp
)
target_include_directories(magsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_core PUBLIC Eigen3::Eigen)
