#pragma once
/// The Sun of a run as the loops read it at every step: the low-precision ephemeris
/// (environment/sun.hpp) evaluated only at knots t_j = j Δ from the epoch, Δ = 600 s, and
/// interpolated between the two knots around t (f = (t − t_j) / Δ, t_j ≤ t < t_j+1): the direction
/// along the chord, the distance linearly,
///   r_Sun(t) = d(t) ĉ,   ĉ = c / |c|,  c = r_j + f (r_j+1 − r_j),   d(t) = |r_j| + f (|r_j+1| − |r_j|),
/// exact at the knots. Why: the Sun moves ~0.04° per minute, and the ephemeris's trigonometry cost
/// about as much as one loop's six-facet loads at every 0.5 s step; with a knot every 600 s its
/// cost leaves the step.
/// Error. Direction: the chord's direction at f errs by (the rate's variation) − (the distance's
/// weighting) = Δ²/8 · λ̈ + Δ²/4 · θ̇ ṙ / r, and for Keplerian motion (r² θ̇ constant,
/// λ̈ = −2 θ̇ ṙ / r) the two cancel: what is left is of third order, measured ≤ 1.3e-13 rad over a
/// year (the test). Distance: d = 1.000140612 − 0.016708617 cos M − 0.000139589 cos 2M au, so
/// Δ²/8 · |d̈| / d ≤ Δ²/8 · n² (0.016708617 + 4 · 0.000139589) / 0.983292 = 3.14e-11 relative (n = Ṁ
/// = 1.991e-7 rad/s; measured 3.13e-11; the chord's own length would err by Δ² n² / 8 = 1.8e-9). Both are far below the
/// ephemeris's own error (1.4e-4 rad, 8.4e-5 au, sun.hpp), and move the shadow's edges by
/// < 1e-12 rad · |r| < 0.01 mm in LEO.
/// The knots depend only on the epoch and t, never on the calls before, so a run's results do not
/// depend on where it started reading. Never throws.
#include <Eigen/Core>

#include "core/time.hpp"
#include "environment/sun.hpp"

namespace magsim {

inline constexpr double kSunKnotSpacing_s = 600.0;  ///< Δ [s]

class InterpolatedSun {
 public:
  explicit InterpolatedSun(UtcTime epoch) : epoch_(epoch) {}
  /// The Sun at t_s seconds after the epoch (any t; the two knots around it are kept for the next call).
  SunPosition At(double t_s);

 private:
  UtcTime epoch_;
  bool have_knots_{false};
  long long knot_{0};                                      ///< j of the knot at or before t
  Eigen::Vector3d r0_I_m_{Eigen::Vector3d::Zero()};        ///< r_Sun(t_j) [m]
  Eigen::Vector3d r1_I_m_{Eigen::Vector3d::Zero()};        ///< r_Sun(t_j+1) [m]
  double d0_m_{0.0}, d1_m_{0.0};                           ///< |r_Sun(t_j)|, |r_Sun(t_j+1)| [m]
};

}  // namespace magsim
