#pragma once
/// The orbit of a scenario as a propagator (orbits/orbit_propagator.hpp), chosen once from
/// `orbit.type`: circular (CircularOrbit, today's), keplerian (RK4, point mass + optional J2) or tle
/// (SGP4 from the TLE epoch to the run's epoch and on).
#include <memory>

#include "orbits/orbit_propagator.hpp"
#include "sim/engine/scenario_config.hpp"

namespace magsim {

/// Throws InputError for a TLE SGP4 cannot start (deep-space set, error at its epoch).
std::unique_ptr<OrbitPropagator> MakeOrbitPropagator(const ScenarioConfig& config);

}  // namespace magsim
