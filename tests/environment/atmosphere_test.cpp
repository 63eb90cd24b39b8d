// Truth sources: the published tables, transcribed into tests/data/ (provenance in
// tests/data/README.md) — Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed.,
// Table 8-4 (vallado_table_8_4.csv) and Montenbruck & Gill, "Satellite Orbits", §3.5.2, the
// Harris–Priester coefficients for mean solar activity (harris_priester_mean.csv); the closed forms
// of the models' interpolation (ρ₀ exp(−Δh/H) inside a band; the geometric mean of the neighbours
// at an interval's midpoint for Harris–Priester); the bulge geometry (apex at the Sun's right
// ascension + lag, antapex opposite, cos^n(ψ/2) = 2^(−n/2) at 90°); the WGS-84 polar radius.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "environment/atmosphere.hpp"
#include "input_error_message.hpp"
#include "tests/environment/data_table.hpp"

namespace magsim {
namespace {

const double kPolarRadius_m = kWgs84SemiMajorAxis_m * (1.0 - kWgs84Flattening);

// A point at geodetic height h on the equator at right ascension α (the equator's geodetic and
// geocentric latitudes agree, so the height is exact).
Eigen::Vector3d Equatorial(double height_m, double ra_rad) {
  return (kWgs84SemiMajorAxis_m + height_m) * Eigen::Vector3d(std::cos(ra_rad), std::sin(ra_rad), 0.0);
}

TEST(environment_atmosphere, ExponentialReproducesValladoTable8_4AtItsBaseHeightsAndInsideItsBands) {
  const magsim_test::DataTable table = magsim_test::ReadDataTable("vallado_table_8_4.csv", 3);
  ASSERT_EQ(table.rows.size(), 28u);
  double max_jump = 0.0;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const double h0_km = table.rows[i][0], rho0 = table.rows[i][1], H_km = table.rows[i][2];
    EXPECT_NEAR(ExponentialDensity_kg_m3(h0_km * 1e3), rho0, 1e-14 * rho0) << h0_km;
    // Inside the band (and above 1000 km in the last one) the band's own exponential.
    const double top_km = i + 1 < table.rows.size() ? table.rows[i + 1][0] : 1500.0;
    for (double f : {0.25, 0.5, 0.9}) {
      const double h_km = h0_km + f * (top_km - h0_km);
      const double expected = rho0 * std::exp(-(h_km - h0_km) / H_km);
      EXPECT_NEAR(ExponentialDensity_kg_m3(h_km * 1e3), expected, 1e-12 * expected) << h_km;
    }
    if (i + 1 < table.rows.size()) {
      const double just_below_km = top_km - 1e-6;  // 1 mm under the next band
      const double expected = rho0 * std::exp(-(just_below_km - h0_km) / H_km);
      EXPECT_NEAR(ExponentialDensity_kg_m3(just_below_km * 1e3), expected, 1e-12 * expected) << top_km;
      const double from_below = rho0 * std::exp(-(top_km - h0_km) / H_km);
      max_jump = std::max(max_jump, std::fabs(table.rows[i + 1][1] / from_below - 1.0));
    }
  }
  std::printf("Table 8-4: largest density jump at a band edge %.3f %%\n", 100.0 * max_jump);
  // Below the table the first band continues.
  EXPECT_NEAR(ExponentialDensity_kg_m3(-1e3), 1.225 * std::exp(1.0 / 7.249), 1e-12);
}

TEST(environment_atmosphere, ExponentialUsesTheGeodeticHeight) {
  // Over the pole the geodetic height is |z| − b; a spherical height |r| − a would be 21.4 km less
  // (and the density 40 % more).
  AtmosphereConfig config;
  config.model = AtmosphereModel::kExponential;
  const Eigen::Vector3d r_pole(0.0, 0.0, kPolarRadius_m + 520e3);
  const double expected = 6.967e-13 * std::exp(-20.0 / 63.822);
  EXPECT_NEAR(Atmosphere(config).Density_kg_m3(r_pole, Eigen::Vector3d::UnitX()), expected, 1e-9 * expected);
}

struct HarrisPriesterSetup {
  magsim_test::DataTable table = magsim_test::ReadDataTable("harris_priester_mean.csv", 3);
  HarrisPriesterConfig config;
  // The Sun on the equator at right ascension −lag, so that the bulge apex is on +x.
  Eigen::Vector3d Sun() const {
    return kAstronomicalUnit_m * Eigen::Vector3d(std::cos(-config.lag_rad), std::sin(-config.lag_rad), 0.0);
  }
  double Density(const Eigen::Vector3d& r_I_m) const {
    AtmosphereConfig atmosphere;
    atmosphere.model = AtmosphereModel::kHarrisPriester;
    atmosphere.harris_priester = config;
    return Atmosphere(atmosphere).Density_kg_m3(r_I_m, Sun());
  }
};

TEST(environment_atmosphere, HarrisPriesterGivesTheTableMaximumAtTheApexAndMinimumAtTheAntapex) {
  HarrisPriesterSetup s;
  ASSERT_EQ(s.table.rows.size(), 50u);
  for (const std::vector<double>& row : s.table.rows) {
    const double h_m = row[0] * 1e3, antapex = row[1] * 1e-12, apex = row[2] * 1e-12;
    for (double n : {2.0, 5.3, 6.0}) {
      s.config.cosine_exponent = n;
      EXPECT_NEAR(s.Density(Equatorial(h_m, 0.0)), apex, 1e-12 * apex) << row[0];
      EXPECT_NEAR(s.Density(Equatorial(h_m, kPi)), antapex, 1e-12 * antapex) << row[0];
    }
    const HarrisPriesterColumns columns = HarrisPriesterColumnsAt(h_m);
    EXPECT_NEAR(columns.antapex_kg_m3, antapex, 1e-12 * antapex);
    EXPECT_NEAR(columns.apex_kg_m3, apex, 1e-12 * apex);
  }
}

TEST(environment_atmosphere, HarrisPriesterInterpolatesExponentiallyBetweenTableHeights) {
  HarrisPriesterSetup s;
  for (std::size_t i = 0; i + 1 < s.table.rows.size(); ++i) {
    const auto& lo = s.table.rows[i];
    const auto& hi = s.table.rows[i + 1];
    // At the midpoint an exponential through both ends gives their geometric mean.
    const HarrisPriesterColumns mid = HarrisPriesterColumnsAt(0.5 * (lo[0] + hi[0]) * 1e3);
    const double antapex = std::sqrt(lo[1] * hi[1]) * 1e-12, apex = std::sqrt(lo[2] * hi[2]) * 1e-12;
    EXPECT_NEAR(mid.antapex_kg_m3, antapex, 1e-12 * antapex) << lo[0];
    EXPECT_NEAR(mid.apex_kg_m3, apex, 1e-12 * apex) << lo[0];
  }
  // Beyond the table the end intervals continue: at 1100 km, 2.5 more 40-km steps of the 960–1000
  // ratio; at 90 km, half a 20-km step back of the 100–120 ratio. Continuous at both ends.
  const HarrisPriesterColumns above = HarrisPriesterColumnsAt(1100e3);
  EXPECT_NEAR(above.antapex_kg_m3, 0.001150e-12 * std::pow(0.001150 / 0.001560, 2.5), 1e-27);
  EXPECT_NEAR(above.apex_kg_m3, 0.01810e-12 * std::pow(0.01810 / 0.02360, 2.5), 1e-26);
  EXPECT_NEAR(HarrisPriesterColumnsAt(90e3).antapex_kg_m3, 497400.0e-12 * std::sqrt(497400.0 / 24900.0), 1e-16);
  for (double edge_m : {100e3, 1000e3}) {
    const double below = HarrisPriesterColumnsAt(edge_m - 1e-3).apex_kg_m3;
    const double at = HarrisPriesterColumnsAt(edge_m).apex_kg_m3;
    EXPECT_NEAR(below, at, 1e-6 * at) << edge_m;
  }
}

TEST(environment_atmosphere, HarrisPriesterBulgePeaksAtTheLaggedSunAndFollowsCosineToTheN) {
  HarrisPriesterSetup s;
  const double h_m = 400e3;
  const HarrisPriesterColumns columns = HarrisPriesterColumnsAt(h_m);
  for (double n : {2.0, 3.0, 4.0, 5.93, 6.0}) {  // whole n/2 by multiplication, the others by std::pow
    s.config.cosine_exponent = n;
    // At 90° from the apex (over the pole, geodetic height |z| − b): cos^n(45°) = 2^(−n/2).
    const Eigen::Vector3d r_pole(0.0, 0.0, kPolarRadius_m + h_m);
    const double expected = columns.antapex_kg_m3 + (columns.apex_kg_m3 - columns.antapex_kg_m3) * std::pow(2.0, -0.5 * n);
    EXPECT_NEAR(s.Density(r_pole), expected, 1e-12 * expected) << n;
  }
  // Round the equator from the Sun's meridian: the density peaks 30° east of the Sun, i.e. at ~14 h
  // local solar time.
  s.config.cosine_exponent = 2.0;
  const double sun_ra = -s.config.lag_rad;
  double best_ra_deg = 0.0, best = 0.0;
  for (int k = 0; k < 3600; ++k) {
    const double ra = sun_ra + k * 0.1 * kDegToRad;
    const double rho = s.Density(Equatorial(h_m, ra));
    ASSERT_GE(rho, columns.antapex_kg_m3 * (1.0 - 1e-12));
    ASSERT_LE(rho, columns.apex_kg_m3 * (1.0 + 1e-12));
    if (rho > best) best = rho, best_ra_deg = k * 0.1;
  }
  EXPECT_NEAR(best_ra_deg, 30.0, 0.05);
}

TEST(environment_atmosphere, HarrisPriesterExponentRunsFromTwoEquatorialToSixPolar) {
  EXPECT_DOUBLE_EQ(HarrisPriesterExponentForInclination(0.0), 2.0);
  EXPECT_DOUBLE_EQ(HarrisPriesterExponentForInclination(0.5 * kPi), 6.0);
  EXPECT_NEAR(HarrisPriesterExponentForInclination(kPi), 2.0, 1e-14);
  EXPECT_NEAR(HarrisPriesterExponentForInclination(97.4 * kDegToRad), HarrisPriesterExponentForInclination(82.6 * kDegToRad),
              1e-14);
  for (double i_deg = 0.0; i_deg <= 180.0; i_deg += 1.0) {
    const double n = HarrisPriesterExponentForInclination(i_deg * kDegToRad);
    HarrisPriesterConfig config;
    config.cosine_exponent = n;
    EXPECT_NO_THROW(config.Validate()) << i_deg;
  }
}

std::string ValidationMessage(const AtmosphereConfig& config) {
  return magsim_test::InputErrorMessage([&] { config.Validate(); });
}

TEST(environment_atmosphere, ValidateNamesTheFieldAndTheRule) {
  AtmosphereConfig config;
  EXPECT_EQ(ValidationMessage(config), "");
  config.harris_priester.cosine_exponent = 7.0;
  EXPECT_EQ(ValidationMessage(config),
            "harris_priester.cosine_exponent: must be in [2, 6] (2 for low-inclination, 6 for polar orbits)");
  config.harris_priester.cosine_exponent = std::nan("");
  EXPECT_NE(ValidationMessage(config).find("harris_priester.cosine_exponent: "), std::string::npos);
  config.harris_priester.cosine_exponent = 2.0;
  config.harris_priester.lag_rad = -0.1;
  EXPECT_EQ(ValidationMessage(config), "harris_priester.lag_rad: must be in [0, π/2] rad (0° to 90°)");
  config.harris_priester.lag_rad = 0.5;
  config.constant_density_kg_m3 = -1e-12;
  EXPECT_EQ(ValidationMessage(config), "constant_density_kg_m3: must be in [0, 2] kg/m³");
  config.constant_density_kg_m3 = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValidationMessage(config), "constant_density_kg_m3: must be in [0, 2] kg/m³");
}

TEST(environment_atmosphere, ConstantModelIgnoresThePosition) {
  AtmosphereConfig config;
  config.model = AtmosphereModel::kConstant;
  config.constant_density_kg_m3 = 3.5e-12;
  for (double h_m : {200e3, 500e3, 5000e3}) {
    EXPECT_EQ(Atmosphere(config).Density_kg_m3(Equatorial(h_m, 1.0), Eigen::Vector3d::UnitX()), 3.5e-12);
  }
  // The constructor validates.
  config.constant_density_kg_m3 = 3.0;
  EXPECT_EQ(magsim_test::InputErrorMessage([&] { Atmosphere{config}; }), "constant_density_kg_m3: must be in [0, 2] kg/m³");
}

}  // namespace
}  // namespace magsim
