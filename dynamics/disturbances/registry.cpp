// The disturbance registry (disturbance.hpp): one line per torque source, in the order the torques
// are summed.
#include <vector>

#include "dynamics/disturbances/aerodynamic_disturbance.hpp"
#include "dynamics/disturbances/gravity_gradient.hpp"
#include "dynamics/disturbances/residual_dipole.hpp"
#include "dynamics/disturbances/solar_radiation_disturbance.hpp"

namespace magsim {
namespace {

std::unique_ptr<Disturbance> MakeGravityGradient(const DisturbanceSetup& s) {
  return s.config.gravity_gradient ? std::make_unique<GravityGradientDisturbance>(s.inertia_kgm2) : nullptr;
}
std::unique_ptr<Disturbance> MakeResidualDipole(const DisturbanceSetup& s) {
  const std::array<double, 3>& m_res = s.config.residual_dipole_Am2;
  const Eigen::Vector3d m(m_res[0], m_res[1], m_res[2]);
  return m.squaredNorm() > 0.0 ? std::make_unique<ResidualDipoleTorque>(m) : nullptr;
}
std::unique_ptr<Disturbance> MakeAerodynamic(const DisturbanceSetup& s) {
  if (!s.config.aerodynamic) return nullptr;
  return std::make_unique<AerodynamicDisturbance>(std::vector<Facet>(s.facets.begin(), s.facets.end()), s.atmosphere);
}
std::unique_ptr<Disturbance> MakeSolarRadiation(const DisturbanceSetup& s) {
  if (!s.config.solar_radiation) return nullptr;
  return std::make_unique<SolarRadiationDisturbance>(std::vector<Facet>(s.facets.begin(), s.facets.end()));
}

bool NoSun(const DisturbanceSetup&) { return false; }
bool AerodynamicReadsSun(const DisturbanceSetup& s) {
  return s.config.aerodynamic && s.atmosphere.model == AtmosphereModel::kHarrisPriester;  // the diurnal bulge
}
bool SolarRadiationReadsSun(const DisturbanceSetup& s) { return s.config.solar_radiation; }

}  // namespace

const std::array<DisturbanceEntry, 4> kDisturbances{{
    {"gravity_gradient", "gravity-gradient torque (point-mass Earth, first order in body size)", "gg",
     &MakeGravityGradient, &NoSun},
    {"residual_dipole_Am2", "torque of a body-fixed residual dipole", "residual", &MakeResidualDipole, &NoSun},
    {"aerodynamic", "drag torque on the facets facing the flow (co-rotating atmosphere)", "aero", &MakeAerodynamic,
     &AerodynamicReadsSun},
    {"solar_radiation", "solar radiation pressure torque on the sunlit facets", "srp", &MakeSolarRadiation,
     &SolarRadiationReadsSun},
}};

}  // namespace magsim
