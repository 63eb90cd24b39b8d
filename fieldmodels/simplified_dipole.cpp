#include "simplified_dipole.hpp"

#include <cmath>

namespace magsim {

Eigen::Vector3d SimplifiedDipoleField_O(double semi_major_axis_m, double inclination_rad, double arg_latitude_rad,
                                        const SimplifiedDipoleParameters& p) {
  const double a = semi_major_axis_m;
  // μ_f in Wb·m over a³ in m³ gives Wb/m² = T.
  const double B0 = p.dipole_strength_Wb_m / (a * a * a);
  const double im = inclination_rad + p.magnetic_tilt_rad;
  return {B0 * std::cos(arg_latitude_rad) * std::sin(im), -B0 * std::cos(im),
          2.0 * B0 * std::sin(arg_latitude_rad) * std::sin(im)};
}

}  // namespace magsim
