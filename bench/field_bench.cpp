// Field-evaluation speed against GeographicLib::SphericalHarmonic.
//
// All benchmarks use the same IGRF-14 coefficients at 2025.0 truncated to the benchmark's degree, and
// the same 1024 random LEO positions in ECEF (cycled), and compute B in ECEF:
//   BM_Field/<n>         magsim SphericalHarmonicField::FieldEcef, one point per call
//   BM_GeographicLib/<n> GeographicLib::SphericalHarmonic (SCHMIDT) value + gradient, B = −a ∇(sum)
//   BM_FieldBatch/<n>    magsim FieldEcefBatch over all 1024 points per call; time is per point
// Ratios are computed by scripts/bench_table.py from the medians of repeated runs.
#include <benchmark/benchmark.h>

#include <GeographicLib/SphericalHarmonic.hpp>
#include <random>
#include <vector>

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/model_catalog.hpp"

namespace {

using magsim::GaussCoefficients;

constexpr int kPoints = 1024;

const std::vector<Eigen::Vector3d>& Points() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> radius(6.7e6, 7.4e6), unit(-1.0, 1.0);
    std::vector<Eigen::Vector3d> p;
    while (static_cast<int>(p.size()) < kPoints) {
      Eigen::Vector3d v(unit(rng), unit(rng), unit(rng));
      if (v.norm() < 0.1 || v.norm() > 1.0) continue;
      p.push_back(v.normalized() * radius(rng));
    }
    return p;
  }();
  return points;
}

const GaussCoefficients& Coefficients() {
  static const GaussCoefficients c = magsim::LoadModel("IGRF14")->At(2025.0);
  return c;
}

void BM_Field(benchmark::State& state) {
  const int degree = static_cast<int>(state.range(0));
  const magsim::SphericalHarmonicField field(Coefficients(), degree);
  const auto& points = Points();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d B = field.FieldEcef(points[i]);
    benchmark::DoNotOptimize(B);
    i = (i + 1) & (kPoints - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_GeographicLib(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const GaussCoefficients& c = Coefficients();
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
  const auto& points = Points();
  std::size_t i = 0;
  for (auto _ : state) {
    double gx, gy, gz;
    const auto& p = points[i];
    harmonic(p.x(), p.y(), p.z(), gx, gy, gz);
    Eigen::Vector3d B(-a * gx, -a * gy, -a * gz);  // same output as BM_Field
    benchmark::DoNotOptimize(B);
    i = (i + 1) & (kPoints - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FieldBatch(benchmark::State& state) {
  const int degree = static_cast<int>(state.range(0));
  const magsim::SphericalHarmonicField field(Coefficients(), degree);
  const auto& points = Points();
  std::vector<Eigen::Vector3d> B(points.size());
  for (auto _ : state) {
    field.FieldEcefBatch(points, B);
    benchmark::DoNotOptimize(B.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
  state.counters["per_point"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kPoints, benchmark::Counter::kIsRate |
                                                                                 benchmark::Counter::kInvert);
}

void Degrees(benchmark::internal::Benchmark* b) {
  for (int n : {1, 2, 3, 4, 6, 8, 10, 12, 13}) b->Arg(n);
}

BENCHMARK(BM_Field)->Apply(Degrees);
BENCHMARK(BM_GeographicLib)->Apply(Degrees);
BENCHMARK(BM_FieldBatch)->Apply(Degrees);

}  // namespace
