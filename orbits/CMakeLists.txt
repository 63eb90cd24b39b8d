# orbits: every propagator a run can fly (circular, Keplerian + J2 by RK4, SGP4 from a TLE), the TLE
# reader, the `orbit` configuration section, the orbital frame O with its angular velocity, and the
# sampled circular tracks of the field-model studies.
add_library(magsim_orbits
  orbit.cpp
  tle.cpp
  sgp4.cpp
  keplerian.cpp
  orbit_propagator.cpp
  orbit_config.cpp
  orbit_track.cpp
)
target_include_directories(magsim_orbits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# magsim_fieldmodels: the GMST rotation to Earth-fixed axes of a sampled track (fieldmodels/frames.hpp).
target_link_libraries(magsim_orbits PUBLIC Eigen3::Eigen Boost::boost magsim_core magsim_fieldmodels)
