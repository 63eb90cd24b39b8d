// The disturbance registry (disturbance.hpp): one line per torque source, in the order the torques
// are summed.
#include "dynamics/disturbances/gravity_gradient.hpp"
#include "dynamics/disturbances/residual_dipole.hpp"

namespace magsim {
namespace {

std::unique_ptr<Disturbance> MakeGravityGradient(const DisturbanceConfig& c, const Eigen::Matrix3d& inertia) {
  return c.gravity_gradient ? std::make_unique<GravityGradientDisturbance>(inertia) : nullptr;
}
std::unique_ptr<Disturbance> MakeResidualDipole(const DisturbanceConfig& c, const Eigen::Matrix3d&) {
  const Eigen::Vector3d m(c.residual_dipole_Am2[0], c.residual_dipole_Am2[1], c.residual_dipole_Am2[2]);
  return m.squaredNorm() > 0.0 ? std::make_unique<ResidualDipoleTorque>(m) : nullptr;
}

}  // namespace

const std::array<DisturbanceEntry, 2> kDisturbances{{
    {"gravity_gradient", "gravity-gradient torque (point-mass Earth, first order in body size)", &MakeGravityGradient},
    {"residual_dipole_Am2", "torque of a body-fixed residual dipole", &MakeResidualDipole},
}};

}  // namespace magsim
