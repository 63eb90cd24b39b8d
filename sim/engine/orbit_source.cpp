#include "orbit_source.hpp"

namespace magsim {

std::unique_ptr<OrbitPropagator> MakeOrbitPropagator(const ScenarioConfig& c) {
  if (c.orbit.type == "keplerian") return MakeKeplerianPropagator(c.orbit.elements, c.orbit.j2);
  if (c.orbit.type == "tle") return MakeSgp4Propagator(c.orbit.tle, c.epoch, c.orbit.tle_where);
  return MakeCircularPropagator(c.orbit);
}

}  // namespace magsim
