// Field-evaluation speed against GeographicLib::SphericalHarmonic.
//
// All benchmarks use the same IGRF-14 coefficients at 2025.0 truncated to the benchmark's degree, and
// the same 1024 random LEO positions in ECEF (cycled), and compute B in ECEF:
//   BM_Field/<n>         magsim SphericalHarmonicField::FieldEcef, one point per call
//   BM_GeographicLib/<n> GeographicLib::SphericalHarmonic (SCHMIDT) value + gradient, B = −a ∇(sum)
//   BM_FieldBatch/<n>    magsim FieldEcefBatch over all 1024 points per call; time is per point
//   BM_FieldGeodeticNed/<n>  the work of the Python module's magsim.field on 10⁶ points, per point:
//                        FieldAtPoints (geodetic → ECEF, the batch, R_NE) over 10⁶ random geodetic
//                        points of one decimal year, written in nT into a new (10⁶, 3) buffer. It is the
//                        like-for-like comparator of python/bench/bench_python.py; its points follow
//                        that script's distribution (latitude, longitude, altitude uniform), not the
//                        1024 ECEF points above. The input checks and the Python layer are not in it.
// The set-up and timed passes of BM_FieldBatch and BM_FieldGeodeticNed are in field_bench_work.hpp,
// shared with the in-process comparator of python/bench/bench_python.py (bench/python).
// Ratios are computed by scripts/bench_table.py from the medians of repeated runs.
#include <benchmark/benchmark.h>

#include <GeographicLib/SphericalHarmonic.hpp>
#include <cstdint>
#include <vector>

#include "bench/field_bench_work.hpp"
#include "core/constants.hpp"

namespace {

using magsim::GaussCoefficients;
using magsim::bench::FieldBenchCoefficients;
using magsim::bench::FieldBenchPoints;
using magsim::bench::kFieldBenchPoints;

void BM_Field(benchmark::State& state) {
  const int degree = static_cast<int>(state.range(0));
  const magsim::SphericalHarmonicField field(FieldBenchCoefficients(), degree);
  const auto& points = FieldBenchPoints();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d B = field.FieldEcef(points[i]);
    benchmark::DoNotOptimize(B);
    i = (i + 1) & (kFieldBenchPoints - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_GeographicLib(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const GaussCoefficients& c = FieldBenchCoefficients();
  // GeographicLib's column-major layout: C(n, m) at m N − m(m − 1)/2 + n; S drops the m = 0 column.
  std::vector<double> C((N + 1) * (N + 2) / 2, 0.0), S(N * (N + 1) / 2, 0.0);
  for (int m = 0; m <= N; ++m) {
    for (int n = m; n <= N; ++n) {
      const int k = m * N - m * (m - 1) / 2 + n;
      if (n >= 1) C[k] = c.g(n, m) * magsim::kTeslaPerNanotesla;
      if (m >= 1) S[k - (N + 1)] = c.h(n, m) * magsim::kTeslaPerNanotesla;
    }
  }
  const double a = magsim::kGeomagneticReferenceRadius_m;
  const GeographicLib::SphericalHarmonic harmonic(C, S, N, a, GeographicLib::SphericalHarmonic::SCHMIDT);
  const auto& points = FieldBenchPoints();
  std::size_t i = 0;
  for (auto _ : state) {
    double gx, gy, gz;
    const auto& p = points[i];
    harmonic(p.x(), p.y(), p.z(), gx, gy, gz);
    Eigen::Vector3d B(-a * gx, -a * gy, -a * gz);  // same output as BM_Field
    benchmark::DoNotOptimize(B);
    i = (i + 1) & (kFieldBenchPoints - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FieldBatch(benchmark::State& state) {
  magsim::bench::FieldBatchWork work(static_cast<int>(state.range(0)));
  for (auto _ : state) work.Pass();
  const double points = static_cast<double>(state.iterations()) * static_cast<double>(work.points_per_pass());
  state.SetItemsProcessed(static_cast<std::int64_t>(points));
  state.counters["per_point"] = benchmark::Counter(points, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// magsim.field's default point count in python/bench/bench_python.py.
constexpr std::size_t kGeodeticPoints = 1'000'000;

void BM_FieldGeodeticNed(benchmark::State& state) {
  magsim::bench::GeodeticNedWork work(static_cast<int>(state.range(0)), kGeodeticPoints);
  for (auto _ : state) work.Pass();
  const double points = static_cast<double>(state.iterations()) * static_cast<double>(work.points_per_pass());
  state.SetItemsProcessed(static_cast<std::int64_t>(points));
  state.counters["per_point"] = benchmark::Counter(points, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void Degrees(benchmark::internal::Benchmark* b) {
  for (int n : {1, 2, 3, 4, 6, 8, 10, 12, 13}) b->Arg(n);
}

BENCHMARK(BM_Field)->Apply(Degrees);
BENCHMARK(BM_GeographicLib)->Apply(Degrees);
BENCHMARK(BM_FieldBatch)->Apply(Degrees);
BENCHMARK(BM_FieldGeodeticNed)->Arg(13)->Unit(benchmark::kMillisecond);

}  // namespace
