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
// Ratios are computed by scripts/bench_table.py from the medians of repeated runs.
#include <benchmark/benchmark.h>

#include <GeographicLib/SphericalHarmonic.hpp>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/point_fields.hpp"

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

// NumPy's advice for a large array's data (numpy/core/src/multiarray/alloc.c does the same): the
// whole 4 kB pages inside [p, p + bytes) may be backed by huge pages.
void AdviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < (std::size_t{4} << 20)) return;
  const std::uintptr_t page = 4096, begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(p) + bytes;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

// magsim.field's default point count in python/bench/bench_python.py.
constexpr std::size_t kGeodeticPoints = 1'000'000;

void BM_FieldGeodeticNed(benchmark::State& state) {
  const int degree = static_cast<int>(state.range(0));
  magsim::GeomagneticField field(magsim::LoadModel("IGRF14"), magsim::FieldKind::kDegree, degree);
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), alt(300.0, 1000.0);
  std::vector<double> lat_deg(kGeodeticPoints), lon_deg(kGeodeticPoints), alt_km(kGeodeticPoints);
  for (std::size_t i = 0; i < kGeodeticPoints; ++i) {
    lat_deg[i] = lat(rng);
    lon_deg[i] = lon(rng);
    alt_km[i] = alt(rng);
  }
  const double year = 2026.0;  // one decimal year for all points: a zero-stride column, as NumPy broadcasts it
  const auto column = [](const std::vector<double>& v) {
    return magsim::StridedDoubles{reinterpret_cast<const char*>(v.data()), sizeof(double)};
  };
  const magsim::FieldPoints points{magsim::PointCoordinates::kGeodetic, kGeodeticPoints,
                                   {reinterpret_cast<const char*>(&year), 0}, column(lat_deg), column(lon_deg),
                                   column(alt_km)};
  for (auto _ : state) {
    // A new, untouched output per call, as magsim.field returns a new array, allocated as NumPy
    // allocates it: malloc, then (for 4 MiB or more) transparent huge pages asked for with madvise,
    // which spares most page faults where the kernel's THP mode is "madvise".
    const std::size_t bytes = 3 * kGeodeticPoints * sizeof(double);
    const std::unique_ptr<double, decltype(&std::free)> ned_nT(static_cast<double*>(std::malloc(bytes)), &std::free);
    AdviseHugePages(ned_nT.get(), bytes);
    magsim::FieldAtPoints(field, points, [&](const magsim::PointFieldBlock& block) {
      // As python/src/field_binding.cpp copies a block out: 3·n consecutive doubles, scaled to nT.
      const double* B_N_T = block.B_N_T.data()->data();
      double* out = ned_nT.get() + 3 * block.first;
      for (std::size_t j = 0; j < 3 * block.B_N_T.size(); ++j) out[j] = B_N_T[j] * magsim::kNanoteslaPerTesla;
    });
    benchmark::DoNotOptimize(ned_nT.get());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kGeodeticPoints));
  state.counters["per_point"] = benchmark::Counter(static_cast<double>(state.iterations()) * kGeodeticPoints,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void Degrees(benchmark::internal::Benchmark* b) {
  for (int n : {1, 2, 3, 4, 6, 8, 10, 12, 13}) b->Arg(n);
}

BENCHMARK(BM_Field)->Apply(Degrees);
BENCHMARK(BM_GeographicLib)->Apply(Degrees);
BENCHMARK(BM_FieldBatch)->Apply(Degrees);
BENCHMARK(BM_FieldGeodeticNed)->Arg(13)->Unit(benchmark::kMillisecond);

}  // namespace
