// Environment and surface-force speed (per call, ns), to be set against BM_PaperManeuver/0's
// ns_per_step run in the same command (the disturbance budget is +15 % on that run):
//   BM_SunPosition              LowPrecisionSunPosition at a new time each call (0.5 s apart)
//   BM_SunAndShadow/0|1         the Sun plus the cylindrical (0) or conical (1) illuminated fraction
//   BM_GeodeticHeight           the closed-form WGS-84 height alone
//   BM_Density/0|1|2            Atmosphere::Density_kg_m3: exponential (0), Harris–Priester (1, n = 6),
//                               constant (2)
//   BM_SurfaceLoads/0|1         AerodynamicLoads_B (0) / SolarRadiationLoads_B (1) on the six facets
//                               of a 3U box, with the signal built from the orbit state (MakeAeroFlow,
//                               MakeSunLight)
//   BM_EnvironmentStep          what one step of one loop needs with everything on: Sun, conical
//                               shadow, Harris–Priester, both signals and both loads
// Positions cycle through 1024 precomputed points of a 500 km sun-synchronous circular orbit, so
// the orbit's own cost is not counted and the branches see realistic day/night and band changes.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "dynamics/disturbances/aerodynamic_torque.hpp"
#include "dynamics/disturbances/srp_torque.hpp"
#include "environment/atmosphere.hpp"
#include "environment/geodetic_height.hpp"
#include "environment/shadow.hpp"
#include "environment/sun.hpp"
#include "orbits/orbit.hpp"

namespace {

constexpr std::size_t kPoints = 1024;
const magsim::UtcTime kEpoch = magsim::UtcFromCalendar(2024, 3, 1);

struct OrbitSamples {
  std::array<Eigen::Vector3d, kPoints> r_I_m, v_I_m_s;
  std::array<Eigen::Matrix3d, kPoints> R_BI;
};

const OrbitSamples& Samples() {
  static const OrbitSamples samples = [] {
    magsim::CircularOrbitParameters p;
    p.altitude_m = 500e3;
    p.inclination_rad = magsim::SunSynchronousInclination_rad(500e3);
    p.raan_rad = 0.6;
    const magsim::CircularOrbit orbit(p);
    OrbitSamples s;
    const double period_s = 2.0 * magsim::kPi / orbit.mean_motion_rad_s();
    for (std::size_t i = 0; i < kPoints; ++i) {
      const magsim::CircularOrbit::State state = orbit.At(period_s * static_cast<double>(i) / kPoints);
      s.r_I_m[i] = state.r_I_m;
      s.v_I_m_s[i] = state.v_I_m_s;
      s.R_BI[i] = magsim::R1(0.01 * i) * magsim::R_OI(state.r_I_m, state.v_I_m_s);  // near nadir pointing
    }
    return s;
  }();
  return samples;
}

const std::array<magsim::Facet, 6>& Box() {
  static const std::array<magsim::Facet, 6> box =
      magsim::BoxFacets({0.1, 0.1, 0.34}, {0.0, 0.0, 0.02}, magsim::SurfaceCoefficients{2.2, 0.1, 0.2});
  return box;
}

void BM_SunPosition(benchmark::State& state) {
  double t_s = 0.0;
  for (auto _ : state) {
    const magsim::SunPosition sun = magsim::LowPrecisionSunPosition(kEpoch.PlusSeconds(t_s));
    benchmark::DoNotOptimize(sun.r_Sun_I_m.data());
    t_s += 0.5;
  }
}
BENCHMARK(BM_SunPosition);

void BM_SunAndShadow(benchmark::State& state) {
  const magsim::ShadowModel model = state.range(0) == 0 ? magsim::ShadowModel::kCylindrical : magsim::ShadowModel::kConical;
  const OrbitSamples& s = Samples();
  double t_s = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const magsim::SunPosition sun = magsim::LowPrecisionSunPosition(kEpoch.PlusSeconds(t_s));
    benchmark::DoNotOptimize(magsim::IlluminatedFraction(model, s.r_I_m[i], sun.r_Sun_I_m));
    t_s += 0.5;
    i = (i + 1) % kPoints;
  }
}
BENCHMARK(BM_SunAndShadow)->Arg(0)->Arg(1);

void BM_GeodeticHeight(benchmark::State& state) {
  const OrbitSamples& s = Samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(magsim::GeodeticHeight_m(s.r_I_m[i]));
    i = (i + 1) % kPoints;
  }
}
BENCHMARK(BM_GeodeticHeight);

void BM_Density(benchmark::State& state) {
  magsim::AtmosphereConfig config;
  config.model = state.range(0) == 0   ? magsim::AtmosphereModel::kExponential
                 : state.range(0) == 1 ? magsim::AtmosphereModel::kHarrisPriester
                                       : magsim::AtmosphereModel::kConstant;
  config.harris_priester.cosine_exponent = 6.0;
  const magsim::Atmosphere atmosphere(config);
  const Eigen::Vector3d r_Sun_I_m = magsim::LowPrecisionSunPosition(kEpoch).r_Sun_I_m;
  const OrbitSamples& s = Samples();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(atmosphere.Density_kg_m3(s.r_I_m[i], r_Sun_I_m));
    i = (i + 1) % kPoints;
  }
}
BENCHMARK(BM_Density)->Arg(0)->Arg(1)->Arg(2);

void BM_SurfaceLoads(benchmark::State& state) {
  const bool aero = state.range(0) == 0;
  const OrbitSamples& s = Samples();
  const Eigen::Vector3d r_Sun_I_m = magsim::LowPrecisionSunPosition(kEpoch).r_Sun_I_m;
  std::size_t i = 0;
  for (auto _ : state) {
    const magsim::SurfaceLoads loads =
        aero ? magsim::AerodynamicLoads_B(Box(), magsim::MakeAeroFlow(s.r_I_m[i], s.v_I_m_s[i], s.R_BI[i], 6.967e-13))
             : magsim::SolarRadiationLoads_B(Box(), magsim::MakeSunLight(s.r_I_m[i], r_Sun_I_m, s.R_BI[i], 1.0));
    benchmark::DoNotOptimize(loads.tau_B_Nm.data());
    i = (i + 1) % kPoints;
  }
}
BENCHMARK(BM_SurfaceLoads)->Arg(0)->Arg(1);

void BM_EnvironmentStep(benchmark::State& state) {
  const OrbitSamples& s = Samples();
  magsim::AtmosphereConfig config;
  config.model = magsim::AtmosphereModel::kHarrisPriester;
  config.harris_priester.cosine_exponent = 6.0;
  const magsim::Atmosphere atmosphere(config);
  double t_s = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const magsim::SunPosition sun = magsim::LowPrecisionSunPosition(kEpoch.PlusSeconds(t_s));
    const double nu = magsim::IlluminatedFractionConical(s.r_I_m[i], sun.r_Sun_I_m);
    const double rho = atmosphere.Density_kg_m3(s.r_I_m[i], sun.r_Sun_I_m);
    const magsim::SurfaceLoads aero =
        magsim::AerodynamicLoads_B(Box(), magsim::MakeAeroFlow(s.r_I_m[i], s.v_I_m_s[i], s.R_BI[i], rho));
    const magsim::SurfaceLoads srp =
        magsim::SolarRadiationLoads_B(Box(), magsim::MakeSunLight(s.r_I_m[i], sun.r_Sun_I_m, s.R_BI[i], nu));
    const Eigen::Vector3d tau_B_Nm = aero.tau_B_Nm + srp.tau_B_Nm;
    benchmark::DoNotOptimize(tau_B_Nm.data());
    t_s += 0.5;
    i = (i + 1) % kPoints;
  }
}
BENCHMARK(BM_EnvironmentStep);

}  // namespace
