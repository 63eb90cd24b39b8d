#pragma once
// The timed work of two field benchmarks, shared by bench/field_bench.cpp (Google Benchmark) and the
// benchmark-only Python module bench/python (_magsim_bench), so that the C++ benchmark and the
// in-process comparator of python/bench/bench_python.py run the same points through the same loop:
//   FieldBatchWork      BM_FieldBatch/<n>: IGRF-14 at 2025.0 truncated to degree n, FieldEcefBatch
//                       over 1024 random LEO positions in ECEF (the same set every time) per pass.
//   GeodeticNedWork     BM_FieldGeodeticNed/<n>: what magsim.field does for N geodetic points of one
//                       decimal year (FieldAtPoints: geodetic → ECEF, the batch, R_NE), written in nT
//                       into a new (N, 3) buffer allocated as NumPy allocates one, per pass.
// Each Pass() ends with the benchmark library's barriers (DoNotOptimize, ClobberMemory), so that the
// compiler can neither drop nor hoist a pass out of either caller's loop.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>
#include <span>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/point_fields.hpp"

namespace magsim::bench {

/// Points of the ECEF benchmarks (a power of two: the one-point benchmarks cycle with a mask).
inline constexpr int kFieldBenchPoints = 1024;

/// 1024 positions with radii uniform in [6700, 7400] km and directions from a rejection-sampled
/// cube (seeded, so every run and every process gets the same set) [m].
inline const std::vector<Eigen::Vector3d>& FieldBenchPoints() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> radius(6.7e6, 7.4e6), unit(-1.0, 1.0);
    std::vector<Eigen::Vector3d> p;
    while (static_cast<int>(p.size()) < kFieldBenchPoints) {
      Eigen::Vector3d v(unit(rng), unit(rng), unit(rng));
      if (v.norm() < 0.1 || v.norm() > 1.0) continue;
      p.push_back(v.normalized() * radius(rng));
    }
    return p;
  }();
  return points;
}

/// IGRF-14 at 2025.0, untruncated [nT].
inline const GaussCoefficients& FieldBenchCoefficients() {
  static const GaussCoefficients c = LoadModel("IGRF14")->At(2025.0);
  return c;
}

/// BM_FieldBatch's pass: B_E [T] of all FieldBenchPoints() by the batch evaluator.
class FieldBatchWork {
 public:
  explicit FieldBatchWork(int degree) : field_(FieldBenchCoefficients(), degree), B_E_T_(FieldBenchPoints().size()) {}
  void Pass() {
    field_.FieldEcefBatch(FieldBenchPoints(), B_E_T_);
    benchmark::DoNotOptimize(B_E_T_.data());
    benchmark::ClobberMemory();
  }
  std::size_t points_per_pass() const { return B_E_T_.size(); }

 private:
  SphericalHarmonicField field_;
  std::vector<Eigen::Vector3d> B_E_T_;  // [T]
};

/// NumPy's advice for a large array's data (numpy/core/src/multiarray/alloc.c does the same): the
/// whole 4 kB pages inside [p, p + bytes) may be backed by huge pages.
inline void AdviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < (std::size_t{4} << 20)) return;
  const std::uintptr_t page = 4096, begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(p) + bytes;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

/// BM_FieldGeodeticNed's pass: B_N [nT] of `points` random geodetic points (latitude, longitude and
/// altitude uniform, as python/bench/bench_python.py draws magsim.field's; seeded) at one decimal
/// year, degree `degree` of IGRF-14. The input checks and the Python layer are not in it.
class GeodeticNedWork {
 public:
  GeodeticNedWork(int degree, std::size_t points)
      : field_(LoadModel("IGRF14"), FieldKind::kDegree, degree), lat_deg_(points), lon_deg_(points), alt_km_(points) {
    std::mt19937 rng(20261221);
    std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), alt(300.0, 1000.0);
    for (std::size_t i = 0; i < points; ++i) {
      lat_deg_[i] = lat(rng);
      lon_deg_[i] = lon(rng);
      alt_km_[i] = alt(rng);
    }
  }
  void Pass() {
    const std::size_t count = lat_deg_.size();
    const auto column = [](const std::vector<double>& v) {
      return StridedDoubles{reinterpret_cast<const char*>(v.data()), sizeof(double)};
    };
    // One decimal year for all points: a zero-stride column, as NumPy broadcasts a scalar.
    const FieldPoints points{PointCoordinates::kGeodetic, count, {reinterpret_cast<const char*>(&kYear), 0},
                             column(lat_deg_), column(lon_deg_), column(alt_km_)};
    // A new, untouched output per pass, as magsim.field returns a new array, allocated as NumPy
    // allocates it: malloc, then (for 4 MiB or more) transparent huge pages asked for with madvise,
    // which spares most page faults where the kernel's THP mode is "madvise".
    const std::size_t bytes = 3 * count * sizeof(double);
    const std::unique_ptr<double, decltype(&std::free)> ned_nT(static_cast<double*>(std::malloc(bytes)), &std::free);
    AdviseHugePages(ned_nT.get(), bytes);
    FieldAtPoints(field_, points, [&](const PointFieldBlock& block) {
      // As python/src/field_binding.cpp copies a block out: 3·n consecutive doubles, scaled to nT.
      const double* B_N_T = block.B_N_T.data()->data();
      double* out = ned_nT.get() + 3 * block.first;
      for (std::size_t j = 0; j < 3 * block.B_N_T.size(); ++j) out[j] = B_N_T[j] * kNanoteslaPerTesla;
    });
    benchmark::DoNotOptimize(ned_nT.get());
    benchmark::ClobberMemory();
  }
  std::size_t points_per_pass() const { return lat_deg_.size(); }

 private:
  static constexpr double kYear = 2026.0;  // [year]
  GeomagneticField field_;
  std::vector<double> lat_deg_, lon_deg_, alt_km_;  // [deg], [deg], [km]
};

}  // namespace magsim::bench
