# environment: what the spacecraft's surroundings are at each step, shared by every loop — the
# geomagnetic field sources (truth and on-board models) evaluated along the orbit, the Sun
# (low-precision ephemeris), the Earth's shadow (illuminated fraction) and the neutral atmosphere's
# density (docs/environment.md); and the paper's field models along a sampled orbit track with their
# truncation errors (the studies and `magsim field --recommend-degree`).
add_library(magsim_environment
  field_source.cpp
  sun.cpp
  sun_track.cpp
  shadow.cpp
  geodetic_height.cpp
  atmosphere.cpp
  track_fields.cpp
  truncation_error.cpp
)
target_include_directories(magsim_environment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_environment PUBLIC Eigen3::Eigen magsim_core magsim_fieldmodels magsim_orbits)
