# environment: what the spacecraft's surroundings are at each step, shared by every loop — the
# geomagnetic field sources (truth and on-board models) evaluated along the orbit.
add_library(magsim_environment
  field_source.cpp
)
target_include_directories(magsim_environment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_environment PUBLIC Eigen3::Eigen magsim_core magsim_fieldmodels)
