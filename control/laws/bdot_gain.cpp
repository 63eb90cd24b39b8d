#include "bdot_gain.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace magsim {

Eigen::Vector3d DipoleAxis_E(double g10, double g11, double h11) { return Eigen::Vector3d(g11, h11, g10).normalized(); }

double OrbitToMagneticEquatorAngle_rad(const Eigen::Vector3d& orbit_normal, const Eigen::Vector3d& dipole_axis) {
  // atan2 of |cross| and |dot| is accurate at both ends, where acos of a clipped dot is not.
  const Eigen::Vector3d h = orbit_normal.normalized(), d = dipole_axis.normalized();
  return std::atan2(h.cross(d).norm(), std::fabs(h.dot(d)));
}

double AvanziniGiuliettiGain_Nms(double n, double J_min, double xi_m) { return 2.0 * n * (1.0 + std::sin(xi_m)) * J_min; }

double SmallestPrincipalInertia_kgm2(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff();
}

}  // namespace magsim
