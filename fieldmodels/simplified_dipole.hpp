#pragma once
/// Simplified dipole model, paper Eq. 15: a dipole with no Earth rotation and no orbit precession,
/// periodic in the orbital frame O (x along velocity, y = −orbit normal, z = nadir):
///   B_x = (μ_f/a³) cos(ω₀t) sin i_m,   B_y = −(μ_f/a³) cos i_m,   B_z = 2 (μ_f/a³) sin(ω₀t) sin i_m
/// with i_m = i + 11.4° (tilt of the magnetic equator) and μ_f = 7.9e15 Wb·m. The phase ω₀t is the
/// argument of latitude, i.e. t counts from the ascending node: this reproduces the field directions
/// of a dipole at the node (horizontal, northward) and at the northern apex (downward).
#include <Eigen/Core>

#include "core/constants.hpp"

namespace magsim {

struct SimplifiedDipoleParameters {
  double dipole_strength_Wb_m{7.9e15};  ///< μ_f [Wb·m] (paper Section 2.3)
  double magnetic_tilt_rad{11.4 * kPi / 180.0};  ///< i_m − i [rad]
};

/// B in the orbital frame [T] for an orbit of radius `semi_major_axis_m` and inclination
/// `inclination_rad`, at argument of latitude `arg_latitude_rad`.
Eigen::Vector3d SimplifiedDipoleField_O(double semi_major_axis_m, double inclination_rad, double arg_latitude_rad,
                                        const SimplifiedDipoleParameters& p = {});

}  // namespace magsim
