#pragma once
/// The Avanzini–Giulietti gain of the normalized B-dot law (J. Guid. Control Dyn. 35(4), 2012):
///   k* = 2 n (1 + sin ξ_m) J_min                                        [N·m·s]
/// n the orbit's mean motion, J_min the smallest principal moment of inertia, ξ_m the inclination of
/// the orbit plane to the geomagnetic equator = the angle between the orbit normal and the dipole
/// axis (taken in [0, π/2]: an axis is a line, its sign does not matter).
/// The dipole axis is the direction of the degree-1 Gauss coefficients (g11, h11, g10) in Earth-fixed
/// axes (the centred dipole's moment is antiparallel to it); the caller rotates it to inertial axes
/// at the epoch. Pure functions; they never throw. Zero vectors give NaN angles (callers validate:
/// a real field model has g10 ≠ 0 and a real orbit a normal).
#include <Eigen/Core>

namespace magsim {

/// Unit vector along (g11, h11, g10) in E; the coefficients in any common unit (e.g. nT).
Eigen::Vector3d DipoleAxis_E(double g10, double g11, double h11);

/// ξ_m ∈ [0, π/2] between the orbit normal and the dipole axis, both in the same frame [rad].
double OrbitToMagneticEquatorAngle_rad(const Eigen::Vector3d& orbit_normal, const Eigen::Vector3d& dipole_axis);

/// k* = 2 n (1 + sin ξ_m) J_min [N·m·s]; n [rad/s], J_min [kg·m²], ξ_m [rad].
double AvanziniGiuliettiGain_Nms(double mean_motion_rad_s, double smallest_inertia_kgm2, double xi_m_rad);

/// Smallest eigenvalue of a symmetric inertia matrix [kg·m²].
double SmallestPrincipalInertia_kgm2(const Eigen::Matrix3d& inertia_kgm2);

}  // namespace magsim
