#include "environment/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <string>

#include "core/input_error.hpp"
#include "environment/geodetic_height.hpp"

namespace magsim {
namespace {

// Vallado (4th ed.) Table 8-4: base height h₀ [km], nominal density ρ₀ [kg/m³], scale height H [km].
struct ExponentialBand {
  double base_km;
  double density_kg_m3;
  double scale_height_km;
};
constexpr std::array<ExponentialBand, 28> kExponentialTable{{
    {0.0, 1.225, 7.249},          {25.0, 3.899e-2, 6.349},      {30.0, 1.774e-2, 6.682},
    {40.0, 3.972e-3, 7.554},      {50.0, 1.057e-3, 8.382},      {60.0, 3.206e-4, 7.714},
    {70.0, 8.770e-5, 6.549},      {80.0, 1.905e-5, 5.799},      {90.0, 3.396e-6, 5.382},
    {100.0, 5.297e-7, 5.877},     {110.0, 9.661e-8, 7.263},     {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},    {140.0, 3.845e-9, 16.149},    {150.0, 2.070e-9, 22.523},
    {180.0, 5.464e-10, 29.740},   {200.0, 2.789e-10, 37.105},   {250.0, 7.248e-11, 45.546},
    {300.0, 2.418e-11, 53.628},   {350.0, 9.518e-12, 53.298},   {400.0, 3.725e-12, 58.515},
    {450.0, 1.585e-12, 60.828},   {500.0, 6.967e-13, 63.822},   {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667},   {800.0, 1.170e-14, 124.64},   {900.0, 5.245e-15, 181.05},
    {1000.0, 3.019e-15, 268.00},
}};

// Montenbruck & Gill §3.5.2, Harris–Priester coefficients for mean solar activity: height [km],
// ρ_m (antapex) and ρ_M (apex) [g/km³ = 1e-12 kg/m³].
struct HarrisPriesterRow {
  double height_km;
  double antapex_g_km3;
  double apex_g_km3;
};
constexpr std::array<HarrisPriesterRow, 50> kHarrisPriesterTable{{
    {100.0, 497400.0, 497400.0}, {120.0, 24900.0, 24900.0}, {130.0, 8377.0, 8710.0},  {140.0, 3899.0, 4059.0},
    {150.0, 2122.0, 2215.0},     {160.0, 1263.0, 1344.0},   {170.0, 800.8, 875.8},    {180.0, 528.3, 601.0},
    {190.0, 361.7, 429.7},       {200.0, 255.7, 316.2},     {210.0, 183.9, 239.6},    {220.0, 134.1, 185.3},
    {230.0, 99.49, 145.5},       {240.0, 74.88, 115.7},     {250.0, 57.09, 93.08},    {260.0, 44.03, 75.55},
    {270.0, 34.30, 61.82},       {280.0, 26.97, 50.95},     {290.0, 21.39, 42.26},    {300.0, 17.08, 35.26},
    {320.0, 10.99, 25.11},       {340.0, 7.214, 18.19},     {360.0, 4.824, 13.37},    {380.0, 3.274, 9.955},
    {400.0, 2.249, 7.492},       {420.0, 1.558, 5.684},     {440.0, 1.091, 4.355},    {460.0, 0.7701, 3.362},
    {480.0, 0.5474, 2.612},      {500.0, 0.3916, 2.042},    {520.0, 0.2819, 1.605},   {540.0, 0.2042, 1.267},
    {560.0, 0.1488, 1.005},      {580.0, 0.1092, 0.7997},   {600.0, 0.08070, 0.6390}, {620.0, 0.06012, 0.5123},
    {640.0, 0.04519, 0.4121},    {660.0, 0.03430, 0.3325},  {680.0, 0.02632, 0.2691}, {700.0, 0.02043, 0.2185},
    {720.0, 0.01607, 0.1779},    {740.0, 0.01281, 0.1452},  {760.0, 0.01036, 0.1190}, {780.0, 0.008496, 0.09776},
    {800.0, 0.007069, 0.08059},  {840.0, 0.004680, 0.05741}, {880.0, 0.003200, 0.04210}, {920.0, 0.002210, 0.03130},
    {960.0, 0.001560, 0.02360},  {1000.0, 0.001150, 0.01810},
}};
constexpr double kKgM3PerGKm3 = 1e-12;

// Per interval i (between rows i and i + 1): ln ρ(h_i) and d ln ρ / dh, for both columns, so that
// a call costs two exp() and no log(). Built once, on first use.
struct HarrisPriesterInterval {
  double base_m;
  double log_antapex, log_antapex_slope_per_m;
  double log_apex, log_apex_slope_per_m;
};
using HarrisPriesterIntervals = std::array<HarrisPriesterInterval, kHarrisPriesterTable.size() - 1>;

HarrisPriesterIntervals BuildHarrisPriesterIntervals() {
  HarrisPriesterIntervals intervals{};
  for (std::size_t i = 0; i + 1 < kHarrisPriesterTable.size(); ++i) {
    const HarrisPriesterRow& lo = kHarrisPriesterTable[i];
    const HarrisPriesterRow& hi = kHarrisPriesterTable[i + 1];
    const double width_m = (hi.height_km - lo.height_km) * 1e3;
    intervals[i] = {lo.height_km * 1e3,
                    std::log(lo.antapex_g_km3 * kKgM3PerGKm3),
                    std::log(hi.antapex_g_km3 / lo.antapex_g_km3) / width_m,
                    std::log(lo.apex_g_km3 * kKgM3PerGKm3),
                    std::log(hi.apex_g_km3 / lo.apex_g_km3) / width_m};
  }
  return intervals;
}

// Index of the band/interval whose base is the last one ≤ h, clamped to [0, last]: below the
// table the first band continues, above it the last.
template <typename Table, typename BaseOf>
std::size_t BandIndex(const Table& table, std::size_t last, double value, BaseOf base_of) {
  const auto it = std::upper_bound(std::begin(table), std::begin(table) + last + 1, value,
                                   [&](double v, const auto& row) { return v < base_of(row); });
  return it == std::begin(table) ? 0 : std::min<std::size_t>(static_cast<std::size_t>(it - std::begin(table)) - 1, last);
}

[[noreturn]] void Reject(const std::string& field, const std::string& rule) { throw InputError(field + ": " + rule); }

}  // namespace

double ExponentialDensity_kg_m3(double geodetic_height_m) {
  const double h_km = geodetic_height_m / 1000.0;  // exact at whole metres, so a band base falls in its own band
  const ExponentialBand& band = kExponentialTable[BandIndex(kExponentialTable, kExponentialTable.size() - 1, h_km,
                                                            [](const ExponentialBand& b) { return b.base_km; })];
  return band.density_kg_m3 * std::exp(-(h_km - band.base_km) / band.scale_height_km);
}

HarrisPriesterColumns HarrisPriesterColumnsAt(double geodetic_height_m) {
  static const HarrisPriesterIntervals kIntervals = BuildHarrisPriesterIntervals();
  const HarrisPriesterInterval& in = kIntervals[BandIndex(
      kIntervals, kIntervals.size() - 1, geodetic_height_m, [](const HarrisPriesterInterval& i) { return i.base_m; })];
  const double dh_m = geodetic_height_m - in.base_m;
  return {std::exp(in.log_antapex + in.log_antapex_slope_per_m * dh_m),
          std::exp(in.log_apex + in.log_apex_slope_per_m * dh_m)};
}

void HarrisPriesterConfig::Validate() const {
  if (!(cosine_exponent >= 2.0 && cosine_exponent <= 6.0)) {
    Reject("cosine_exponent", "must be in [2, 6] (2 for low-inclination, 6 for polar orbits)");
  }
  if (!(lag_rad >= 0.0 && lag_rad <= 0.5 * kPi)) Reject("lag_rad", "must be in [0, π/2] rad (0° to 90°)");
}

double HarrisPriesterExponentForInclination(double inclination_rad) {
  const double s = std::sin(inclination_rad);
  return 2.0 + 4.0 * s * s;
}

void AtmosphereConfig::Validate() const {
  try {
    harris_priester.Validate();
  } catch (const InputError& e) {
    throw InputError(std::string("harris_priester.") + e.what());
  }
  if (!(constant_density_kg_m3 >= 0.0 && constant_density_kg_m3 <= 2.0)) {
    Reject("constant_density_kg_m3", "must be in [0, 2] kg/m³");
  }
}

Atmosphere::Atmosphere(const AtmosphereConfig& config)
    : config_(config),
      cos_lag_(std::cos(config.harris_priester.lag_rad)),
      sin_lag_(std::sin(config.harris_priester.lag_rad)),
      whole_half_exponent_(0) {
  config_.Validate();
  const double half = 0.5 * config.harris_priester.cosine_exponent;
  if (half == std::floor(half)) whole_half_exponent_ = static_cast<int>(half);
}

double Atmosphere::Density_kg_m3(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& r_Sun_I_m) const {
  switch (config_.model) {
    case AtmosphereModel::kExponential:
      return ExponentialDensity_kg_m3(GeodeticHeight_m(r_I_m));
    case AtmosphereModel::kHarrisPriester:
      return HarrisPriester_kg_m3(r_I_m, r_Sun_I_m);
    case AtmosphereModel::kConstant:
      return config_.constant_density_kg_m3;
  }
  return config_.constant_density_kg_m3;  // unreachable: every enumerator returns above
}

double Atmosphere::HarrisPriester_kg_m3(const Eigen::Vector3d& r_I_m, const Eigen::Vector3d& r_Sun_I_m) const {
  const HarrisPriesterColumns columns = HarrisPriesterColumnsAt(GeodeticHeight_m(r_I_m));
  // The apex: the Sun's direction turned east about the pole by the lag (same declination,
  // right ascension + lag).
  const Eigen::Vector3d apex(cos_lag_ * r_Sun_I_m.x() - sin_lag_ * r_Sun_I_m.y(),
                             sin_lag_ * r_Sun_I_m.x() + cos_lag_ * r_Sun_I_m.y(), r_Sun_I_m.z());
  // cos²(ψ/2) = (1 + cos ψ) / 2, clamped at 0 against round-off at the antapex.
  const double norms2 = r_I_m.squaredNorm() * apex.squaredNorm();
  const double cos_psi = norms2 > 0.0 ? r_I_m.dot(apex) / std::sqrt(norms2) : 0.0;
  const double cos2_half_psi = std::max(0.0, 0.5 * (1.0 + cos_psi));
  double bulge = 1.0;
  if (whole_half_exponent_ > 0) {
    for (int k = 0; k < whole_half_exponent_; ++k) bulge *= cos2_half_psi;
  } else {
    bulge = std::pow(cos2_half_psi, 0.5 * config_.harris_priester.cosine_exponent);
  }
  return columns.antapex_kg_m3 + (columns.apex_kg_m3 - columns.antapex_kg_m3) * bulge;
}

}  // namespace magsim
