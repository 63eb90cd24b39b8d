#pragma once
/// Neutral-atmosphere density ρ [kg/m³] at a satellite's position, three models:
///
/// (a) Exponential, Vallado, "Fundamentals of Astrodynamics and Applications" (4th ed.), §8.6.2,
///     Table 8-4: 28 bands with base height h₀, nominal density ρ₀ and scale height H,
///       ρ(h) = ρ₀ exp(−(h − h₀) / H)   for h₀ ≤ h < h₀ of the next band.
///     The table covers 0–1000 km; its last band (h₀ = 1000 km, H = 268 km) continues above 1000 km
///     and its first (h₀ = 0, H = 7.249 km) below 0 km. The bands do not join continuously: at the
///     band edges the density jumps by up to 0.14 % (test), as in the book.
/// (b) Harris–Priester, Montenbruck & Gill, "Satellite Orbits" (2000), §3.5.2, with their table of
///     ρ_m(h) (antapex, night) and ρ_M(h) (apex, day) from 100 to 1000 km: in each interval
///     [h_i, h_i+1] both follow exponentials through the tabulated values,
///       ρ_m(h) = ρ_m(h_i) exp((h_i − h) / H_m,i),  H_m,i = (h_i − h_i+1) / ln(ρ_m(h_i+1) / ρ_m(h_i)),
///     (likewise ρ_M), and the diurnal bulge mixes them,
///       ρ = ρ_m + (ρ_M − ρ_m) cosⁿ(ψ/2),   cosⁿ(ψ/2) = ((1 + r̂·ê_b) / 2)^(n/2),
///     with ê_b the bulge apex: the Sun's declination and the Sun's right ascension plus the lag
///     (30°: the density peaks at ~14 h local time). n = 2 for low-inclination and 6 for polar orbits
///     (M&G); HarrisPriesterExponentForInclination interpolates between them. Outside 100–1000 km
///     (where M&G's code returns 0) the end intervals' exponentials continue, so ρ stays continuous.
/// (c) Constant: ρ = ρ₀ everywhere, for studies.
///
/// Height: geodetic, above the WGS-84 ellipsoid (environment/geodetic_height.hpp), as both tables
/// are given; a spherical height |r| − a would be up to 21 km low at the poles (a factor ~1.4 at
/// 500 km).
/// Solar activity: both tables are static. Vallado builds Table 8-4 from the U.S. Standard
/// Atmosphere 1976 and CIRA-72; Montenbruck & Gill's coefficients are for mean solar activity.
/// Neither varies with the solar cycle (an order of magnitude or more at 500 km from minimum to
/// maximum), geomagnetic storms, season or latitude; the exponential model has no day/night
/// variation.
///
/// r_I_m and r_Sun_I_m are in I (any frame common to both works: only r̂·ê_b and the height enter,
/// and the lag is a rotation about z, the pole of both I and E). Never throws; no allocation;
/// finite for |r| ≥ 1000 km (GeodeticHeight_m's precondition).
#include <Eigen/Core>

#include "core/constants.hpp"

namespace magsim {

/// Vallado Table 8-4 at geodetic height h (see the header for below 0 and above 1000 km).
double ExponentialDensity_kg_m3(double geodetic_height_m);

struct HarrisPriesterConfig {
  double cosine_exponent{2.0};         ///< n [-], in [2, 6]: 2 for low-inclination, 6 for polar orbits
  double lag_rad{30.0 * kDegToRad};    ///< bulge apex east of the Sun in right ascension [rad], in [0, π/2]
  /// Throws InputError "<field>: <rule>" for a value outside its range or not finite.
  void Validate() const;
};

/// n for an orbit of inclination i: 2 + 4 sin²(i), from 2 (equatorial) to 6 (polar), a retrograde
/// orbit like its prograde mirror. M&G give only the two ends; the smooth sin² blend between them
/// is magsim's choice, not theirs.
double HarrisPriesterExponentForInclination(double inclination_rad);

/// ρ_m and ρ_M of the table at geodetic height h (exponential in each interval; the header says
/// what happens outside 100–1000 km) [kg/m³].
struct HarrisPriesterColumns {
  double antapex_kg_m3;  ///< ρ_m(h), the night-side minimum [kg/m³]
  double apex_kg_m3;     ///< ρ_M(h), the day-side maximum [kg/m³]
};
HarrisPriesterColumns HarrisPriesterColumnsAt(double geodetic_height_m);

enum class AtmosphereModel { kExponential, kHarrisPriester, kConstant };

/// One atmosphere component: the model and its parameters.
struct AtmosphereConfig {
  AtmosphereModel model{AtmosphereModel::kExponential};
  HarrisPriesterConfig harris_priester;          ///< used by kHarrisPriester
  double constant_density_kg_m3{6.967e-13};     ///< used by kConstant (default: Table 8-4 at 500 km) [kg/m³], in [0, 2]
  /// Throws InputError "<field>: <rule>" (the Harris–Priester fields prefixed "harris_priester.").
  void Validate() const;
};

/// An atmosphere built once from its configuration: what a call would otherwise recompute (the
/// lag's sine and cosine, whether n/2 is a whole number so that cosⁿ(ψ/2) is a few multiplications
/// instead of std::pow) is worked out here.
class Atmosphere {
 public:
  /// Throws InputError "<field>: <rule>" (AtmosphereConfig::Validate).
  explicit Atmosphere(const AtmosphereConfig& config);
  /// ρ at r_I_m by the configured model; r_Sun_I_m is read only by Harris–Priester. Never throws.
  double Density_kg_m3(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& r_Sun_I_m) const;

 private:
  double HarrisPriester_kg_m3(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& r_Sun_I_m) const;

  AtmosphereConfig config_;
  double cos_lag_, sin_lag_;
  int whole_half_exponent_;  ///< n/2 when n ∈ {2, 4, 6}, else 0 (then std::pow)
};

}  // namespace magsim
