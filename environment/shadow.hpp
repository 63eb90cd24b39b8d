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
/// Quick exits: the overlap is needed only near the shadow. The discs overlap exactly where the
/// satellite is inside the penumbra cone (the lines touching both spheres that cross between them,
/// half-angle f with sin f = (R☉ + R⊕)/|r_Sun|), and the Earth's disc covers the Sun's exactly
/// inside the umbra cone (sin f_u = (R☉ − R⊕)/|r_Sun|) behind the Earth. With the satellite at
/// `along` = r·ŝ towards the Sun and ρ off the Sun line, IlluminatedFractionConical returns 1 when ρ
/// exceeds an upper bound of the penumbra cone's radius there, R⊕ (1 + s²) − along · s (along ≥ 0)
/// or + |along| s (1 + s²) (along < 0), by a margin of 1 m + 1e-6 |r|, and 0 when behind the Earth
/// ρ is below a lower bound of the umbra cone's radius, R⊕ − |along| s_u (1 + s_u²), by the same
/// margin; otherwise (and for s ≥ 0.01, a Sun nearer than 0.5 au) the disc overlap decides. The
/// margin is 1e-6 rad seen from the satellite, far above the overlap's rounding (~1e-8 rad at
/// worst), so the quick exits return exactly what the overlap would (test: bit-equal at random
/// places and along the cones' edges); in LEO they spare the trigonometry on all but ~10 % of an
/// orbit.
/// Preconditions: |r| > R⊕ and |r_Sun − r| > R☉ (outside both bodies). Inside, the arguments of
/// asin/acos are clamped, so the result stays a number in [0, 1]. Never throws; no allocation.
#include <Eigen/Core>

namespace magsim {

enum class ShadowModel { kCylindrical, kConical };

double IlluminatedFractionCylindrical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);
double IlluminatedFractionConical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);
/// The conical model's disc overlap at every place, without the quick exits (the reference the
/// quick exits are tested against).
double IlluminatedFractionConicalDiscs(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);
double IlluminatedFraction(ShadowModel model, const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m);

}  // namespace magsim
