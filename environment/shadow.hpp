#pragma once
/// The Earth's shadow as the illuminated fraction ν ∈ [0, 1] of the solar disc seen from the
/// satellite (Montenbruck & Gill, "Satellite Orbits", 2000, §3.4.2). Both positions in one frame
/// (magsim's I; any frame works as long as it is the same for both), from the Earth's centre.
/// The Earth is a sphere of radius R⊕ = WGS-84 a (the ellipsoid's polar flattening, up to 21 km,
/// is not modelled), the Sun a uniform disc of radius R☉ (environment/sun.hpp).
///
/// Cylindrical: ν = 0 behind the Earth (r·ŝ < 0) inside the cylinder of radius R⊕ along the
/// Sun line (|r − (r·ŝ) ŝ| < R⊕, ŝ = r_Sun/|r_Sun|), else 1. No penumbra.
///
/// Conical: the apparent radii of the Sun and the Earth and their apparent separation,
///   a = asin(R☉ / |r_Sun − r|),  b = asin(R⊕ / |r|),  c = acos(−r·(r_Sun − r) / (|r| |r_Sun − r|)),
/// give full sun for c ≥ a + b, umbra (ν = 0) for c ≤ b − a, an annulus ν = 1 − b²/a² for c ≤ a − b
/// (only beyond ~1.4e6 km), and otherwise the overlap A of two flat discs, ν = 1 − A / (π a²). M&G
/// write it A = a² acos(x/a) + b² acos((c − x)/b) − c y with x = (c² + a² − b²)/(2c), y = √(a² − x²);
/// near the two tangencies its terms cancel (acos near ±1), which moved the computed penumbra edge
/// by up to 1.4e-7 rad (0.15 s) in LEO. magsim evaluates the same area as the sum of the two
/// circular segments cut by the common chord, R² (α − sin α cos α) with α = atan2(y, x) for the Sun
/// and atan2(y, c − x) for the Earth, a ∓ x as products of the gaps to the tangencies and the
/// segment by its Taylor series below 0.01 rad: the edges then agree with the closed-form tangent
/// cones to 1.5e-13 rad (test).
/// Accuracy against the exact fraction of a uniform spherical cap hidden by the Earth's spherical
/// cap (an independent 1-D quadrature in the test): |Δν| ≤ 2.4e-4 from 300 to 2000 km (the flat
/// disc bends the Earth's 66°-wide limb wrongly across the Sun's 0.53°). Not modelled: limb
/// darkening, the atmosphere's refraction and extinction (they widen the effective shadow by
/// ~20–50 km of grazing height), the Moon's shadow.
///
/// Preconditions: |r| > R⊕ and |r_Sun − r| > R☉ (outside both bodies). Inside, the arguments of
/// asin/acos are clamped, so the result stays a number in [0, 1]. Never throws; no allocation.
#include <Eigen/Core>

namespace magsim {

enum class ShadowModel { kCylindrical, kConical };

double IlluminatedFractionCylindrical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);
double IlluminatedFractionConical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);
double IlluminatedFraction(ShadowModel model, const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);

}  // namespace magsim
