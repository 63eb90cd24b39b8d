// Physical invariants of the evaluated field: B = −∇V of a harmonic potential is divergence- and
// curl-free outside the sources, a pure dipole falls as r⁻³, the field is continuous through the
// poles (no 1/sin θ left), and longitude is periodic. Also the ECEF orientation of the axial dipole
// and batch = single-point evaluation.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <utility>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/frames.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/column_sweep.hpp"
#include "fieldmodels/spherical_harmonic.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

std::shared_ptr<const CoefficientModel> Igrf14() { return LoadModel(magsim_test::DataFile("igrf/IGRF14.SHC")); }

// Full IGRF14 (degree 13) at 2025.0.
SphericalHarmonicField Reference2025() { return SphericalHarmonicField(Igrf14()->At(2025.0), 13); }

// Random LEO point: radius 6778–8378 km (400–2000 km altitude), uniform direction.
Eigen::Vector3d DrawLeo(std::mt19937& rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> radius(6778e3, 8378e3);
  Eigen::Vector3d u(gauss(rng), gauss(rng), gauss(rng));
  return radius(rng) * u.normalized();
}

// --- ∇·B = 0 and ∇×B = 0 --------------------------------------------------------------------------
// Central differences with step h: truncation error of a derivative ≈ (h²/6)·|∂³B|, and the field
// varies on the scale r/(n + 2), so relative to |B|/r the truncation is ≈ (h/r)²(n + 2)³/6 ≈ 1e-9 for
// h = 20 m, r = 6.8e6 m even at n = 13 (and 1e-11 for the dominant dipole). Rounding: the field is
// computed to ~1e-15 |B|, giving ~1e-15·|B|/h = 3.4e-10 |B|/r. Each of ∇·B and the ∇×B components
// sums up to three derivatives, so the budget is ~3e-9 |B|/r; the tolerance 2e-8 |B|/r keeps a
// 6× margin yet is 7 orders of magnitude below the |B|/r-sized error a sign or factor bug in any
// component would cause (|∂B_i/∂x_j| ~ 3|B|/r).
constexpr double kFdStep_m = 20.0;
constexpr double kTolDivCurl = 2e-8;  // × |B|/r

TEST(FieldPhysics, DivergenceAndCurlVanishAtRandomLeoPoints) {
  // Truth: invariant (Maxwell: ∇·B = 0; B = −∇V in the source-free region: ∇×B = 0).
  const SphericalHarmonicField field = Reference2025();
  std::mt19937 rng(42u);
  double worst_div = 0.0, worst_curl = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d r = DrawLeo(rng);
    Eigen::Matrix3d J;  // J(i, j) = ∂B_i/∂x_j
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d dx = Eigen::Vector3d::Unit(j) * kFdStep_m;
      J.col(j) = (field.FieldEcef(r + dx) - field.FieldEcef(r - dx)) / (2.0 * kFdStep_m);
    }
    const double scale = field.FieldEcef(r).norm() / r.norm();  // |B|/r [T/m]
    const double div = J.trace();
    const Eigen::Vector3d curl(J(2, 1) - J(1, 2), J(0, 2) - J(2, 0), J(1, 0) - J(0, 1));
    worst_div = std::max(worst_div, std::fabs(div) / scale);
    worst_curl = std::max(worst_curl, curl.norm() / scale);
    ASSERT_LE(std::fabs(div), kTolDivCurl * scale) << "r=" << r.transpose();
    ASSERT_LE(curl.norm(), kTolDivCurl * scale) << "r=" << r.transpose();
    // Not a vacuous check: the gradient itself is of order |B|/r.
    ASSERT_GT(J.norm(), 0.5 * scale);
  }
  std::printf("worst |div B| = %.3g, |curl B| = %.3g (units of |B|/r)\n", worst_div, worst_curl);
}

// --- r⁻³ of a dipole --------------------------------------------------------------------------------
// For a pure dipole B(2r) = B(r)/8 exactly; in floating point the evaluator's (a/r)^3 product and
// the sums introduce a few ulps: 1e-12 relative is a 1000-ulp margin.
constexpr double kTolDipoleRatio = 1e-12;

TEST(FieldPhysics, DipoleFallsAsInverseCube) {
  // Truth: closed form B_dipole ∝ (a/r)³ at fixed direction (Eq. 13).
  GeomagneticField dipole(Igrf14(), FieldKind::kDipole);
  dipole.SetDecimalYear(2025.0);
  std::mt19937 rng(5u);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d r = DrawLeo(rng);
    const Eigen::Vector3d B1 = dipole.FieldEcef(r), B2 = dipole.FieldEcef(2.0 * r), B10 = dipole.FieldEcef(10.0 * r);
    EXPECT_LE((B1 - 8.0 * B2).norm(), kTolDipoleRatio * B1.norm());       // vector, not only magnitude
    EXPECT_LE((B1 - 1000.0 * B10).norm(), kTolDipoleRatio * B1.norm());   // B·r³ constant along the ray
  }
}

TEST(FieldPhysics, FullModelRatioTendsToEightAtLargeRadius) {
  // Truth: asymptotics. Along a ray, B(r) = (a/r)³ [D + (a/r) Q + (a/r)² O + …] with D, Q, O the
  // dipole, quadrupole and octupole fields at r = a. Expanding |B| to second order,
  //   |B(r)|/|B(2r)| − 8 = 4 x (a/r) + ε,   x = D·Q/|D|²,
  //   |ε| ≤ 16 [(|Q|/|D|)² + |O|/|D| + |Σ_{n≥4}|/|D|] (a/r)²,
  // the (a/r)² bound being the size of every second-order term with a factor 2 of margin.
  // The ratio must tend to 8, and its approach must have exactly the predicted first-order slope.
  const SphericalHarmonicField field = Reference2025();
  const GaussCoefficients c = Igrf14()->At(2025.0);
  const SphericalHarmonicField n1(c, 1), n2(c, 2), n3(c, 3);
  constexpr double a = kGeomagneticReferenceRadius_m;
  std::mt19937 rng(6u);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d u = DrawLeo(rng).normalized();
    const Eigen::Vector3d D = n1.FieldEcef(a * u);
    const Eigen::Vector3d Q = n2.FieldEcef(a * u) - D;
    const Eigen::Vector3d O = n3.FieldEcef(a * u) - D - Q;
    const Eigen::Vector3d rest = field.FieldEcef(a * u) - D - Q - O;
    const double x = D.dot(Q) / D.squaredNorm();
    const double q = Q.norm() / D.norm();
    const double second_order = 16.0 * (q * q + O.norm() / D.norm() + rest.norm() / D.norm());
    for (double k : {10.0, 100.0, 1000.0}) {
      const Eigen::Vector3d r = k * a * u;
      const double excess = field.FieldEcef(r).norm() / field.FieldEcef(2.0 * r).norm() - 8.0;
      EXPECT_NEAR(excess, 4.0 * x / k, second_order / (k * k)) << "k=" << k << " x=" << x;
    }
  }
}

// --- Poles ------------------------------------------------------------------------------------------

TEST(FieldPhysics, GeodeticPoleIsContinuousInNed) {
  // Truth: invariant (continuity). Between geodetic latitude 90° − δ and 90° at the same longitude,
  // the NED components change by O(δ): the point moves ≈ R δ and the NED frame turns by δ. The bound
  // is built from the same model's change over a 100× larger step: Δ(δ) ≤ 2·Δ(100 δ)/100 + 1e-6 nT
  // (linear in δ, margin 2; the 1e-6 nT ≈ 2e-11 |B| floor is far above double rounding, ~1e-10 nT).
  // A 1/sin θ left in B_φ, or a wrong pole basis, would make Δ(δ) not shrink with δ at all.
  const SphericalHarmonicField field = Reference2025();
  constexpr double kDelta_deg = 1e-4;
  for (double lat_pole : {90.0, -90.0}) {
    for (double lon_deg : {-150.0, -30.0, 0.0, 45.0, 120.0}) {
      for (double h_m : {0.0, 500e3}) {
        const double sign = lat_pole > 0 ? 1.0 : -1.0;
        auto ned = [&](double lat_deg) {
          const double lat = lat_deg * kDegToRad, lon = lon_deg * kDegToRad;
          return Eigen::Vector3d(R_NE(lat, lon) * field.FieldEcef(GeodeticToEcef({lat, lon, h_m})) *
                                 kNanoteslaPerTesla);
        };
        const Eigen::Vector3d at_pole = ned(lat_pole);
        ASSERT_TRUE(at_pole.allFinite());
        const double small = (ned(lat_pole - sign * kDelta_deg) - at_pole).norm();
        const double big = (ned(lat_pole - sign * 100.0 * kDelta_deg) - at_pole).norm();
        EXPECT_LE(small, 2.0 * big / 100.0 + 1e-6) << "pole " << lat_pole << " lon " << lon_deg << " h " << h_m;
        EXPECT_LT(small, 5.0) << "nT";  // and absolutely small: ~11 m of motion at ≲ 0.05 nT/m
      }
    }
  }
}

TEST(FieldPhysics, EcefFieldOnTheAxisIsFiniteAndTheLimit) {
  // Truth: invariant (continuity of the Cartesian field). At x = y = 0 exactly, FieldEcef must be
  // finite and equal to the limit approached from any direction. Off the axis by ρ the field moves by
  // |∇B| ρ, and near the axis |∂B_x/∂x| ≈ (3/2)|B|/|z| (from ∇·B = 0 and ∂B_z/∂z ≈ −3B_z/z), so the
  // bound is 2·(3|B|/|z|)·ρ (margin 4 over 1.5) plus 1e-15 |B| for rounding. It must hold at
  // ρ = 1 mm and at 1 µm: a direction-dependent value at the pole (a 1/sin θ residue, a wrong
  // basis) would not shrink with ρ.
  const SphericalHarmonicField field = Reference2025();
  for (double z : {6356752.0, -6356752.0, 7000e3, -7000e3, 20000e3}) {
    const Eigen::Vector3d on_axis(0.0, 0.0, z);
    const Eigen::Vector3d B0 = field.FieldEcef(on_axis);
    ASSERT_TRUE(B0.allFinite());
    const SphericalField S0 = field.FieldSpherical(on_axis);
    ASSERT_TRUE(std::isfinite(S0.B_r_T) && std::isfinite(S0.B_theta_T) && std::isfinite(S0.B_phi_T));
    for (double rho : {1e-3, 1e-6}) {
      const double bound = 2.0 * 3.0 * B0.norm() / std::fabs(z) * rho + 1e-15 * B0.norm();
      for (int k = 0; k < 8; ++k) {
        const double angle = k * kPi / 4.0;
        const Eigen::Vector3d near(rho * std::cos(angle), rho * std::sin(angle), z);
        EXPECT_LE((field.FieldEcef(near) - B0).norm(), bound) << "z=" << z << " rho=" << rho << " direction " << k;
      }
    }
  }
}

TEST(FieldPhysics, LongitudeWrapsWithPeriod360Degrees) {
  // Truth: invariant (longitude is periodic). −180°, 180° and 540° name the same meridian; positions
  // agree to ~1e-9 m (sin/cos of 3π vs π) and NED frames to ~1e-16 rad, so NED fields agree to 1e-12 |B|.
  const SphericalHarmonicField field = Reference2025();
  for (double lat_deg : {-60.0, 0.0, 33.3, 89.0}) {
    for (double h_m : {0.0, 400e3}) {
      auto ned = [&](double lon_deg) {
        const double lat = lat_deg * kDegToRad, lon = lon_deg * kDegToRad;
        return Eigen::Vector3d(R_NE(lat, lon) * field.FieldEcef(GeodeticToEcef({lat, lon, h_m})));
      };
      const Eigen::Vector3d a = ned(-180.0), b = ned(180.0), c = ned(540.0);
      EXPECT_LE((a - b).norm(), 1e-12 * a.norm()) << lat_deg;
      EXPECT_LE((a - c).norm(), 1e-12 * a.norm()) << lat_deg;
      // Also an ordinary meridian: 10° = 370° = −350°.
      const Eigen::Vector3d d = ned(10.0), e = ned(370.0), f = ned(-350.0);
      EXPECT_LE((d - e).norm(), 1e-12 * d.norm()) << lat_deg;
      EXPECT_LE((d - f).norm(), 1e-12 * d.norm()) << lat_deg;
    }
  }
}

// --- Orientation and batch --------------------------------------------------------------------------

TEST(FieldPhysics, AxialDipoleVectorsInEcef) {
  // Truth: closed form of an axial dipole (Eq. 14) with g10 < 0 (IGRF14 2025: g10 = −29350.0 nT):
  // at the equator (a, 0, 0) the field is horizontal and points north (+z) with |g10|; on the axis
  // it is parallel to the dipole moment (−z) with 2|g10|: down at the north pole (0, 0, a), up
  // (outward, also −z) at the south pole.
  GeomagneticField cd(Igrf14(), FieldKind::kCenteredDipole);
  cd.SetDecimalYear(2025.0);
  constexpr double g10_T = -29350.0e-9;
  constexpr double a = kGeomagneticReferenceRadius_m;
  constexpr double kTol_T = 1e-18;  // ≈ 300 ulp of the 3e-5 T components (ulp 3.4e-21 T)
  const Eigen::Vector3d equator = cd.FieldEcef({a, 0.0, 0.0});
  EXPECT_NEAR(equator.x(), 0.0, kTol_T);
  EXPECT_NEAR(equator.y(), 0.0, kTol_T);
  EXPECT_NEAR(equator.z(), -g10_T, 1e-12 * std::fabs(g10_T));
  const Eigen::Vector3d north = cd.FieldEcef({0.0, 0.0, a});
  EXPECT_NEAR(north.x(), 0.0, kTol_T);
  EXPECT_NEAR(north.y(), 0.0, kTol_T);
  EXPECT_NEAR(north.z(), 2.0 * g10_T, 1e-12 * std::fabs(g10_T));
  const Eigen::Vector3d south = cd.FieldEcef({0.0, 0.0, -a});
  EXPECT_NEAR(south.z(), 2.0 * g10_T, 1e-12 * std::fabs(g10_T));
  // Tilted dipole: the g11 term alone at (0, a, 0) (φ = 90°): Eq. 13 gives B_r = 0 from g11, and
  // with h11 alone B_r = 2 h11 along +y.
  GaussCoefficients h11_only(1);
  h11_only.h_nT[TriangularIndex(1, 1)] = 1000.0;
  const Eigen::Vector3d B = SphericalHarmonicField(h11_only, 1).FieldEcef({0.0, a, 0.0});
  EXPECT_NEAR(B.y(), 2.0 * 1000e-9, 1e-12 * 2000e-9);
  EXPECT_NEAR(B.x(), 0.0, kTol_T);
  EXPECT_NEAR(B.z(), 0.0, kTol_T);
}

TEST(FieldPhysics, BatchEqualsSinglePointEvaluationBitForBit) {
  // Truth: invariant (the batch paths compute the same function as FieldEcef, term by term in the
  // same order, so `magsim field` and the Python module, which evaluate in batches, print what the
  // single-point evaluation gives). Sizes that are not a multiple of the lane width; points on the
  // axis (both poles), in the equatorial plane with z = +0 and z = −0, on the x and y axes, and
  // random LEO points; every degree and the centred dipole (zero coefficients, exactly zero B_φ).
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  GaussCoefficients centered = Igrf14()->At(2023.7);
  for (int n = 1; n <= centered.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (n > 1 || m > 0) centered.g_nT[TriangularIndex(n, m)] = centered.h_nT[TriangularIndex(n, m)] = 0.0;
    }
  }
  std::vector<std::pair<GaussCoefficients, int>> cases{{centered, 1}, {centered, 13}};
  for (int degree = 1; degree <= 13; ++degree) cases.emplace_back(Igrf14()->At(2023.7), degree);
  for (const auto& [coefficients, degree] : cases) {
    const SphericalHarmonicField field(coefficients, degree);
    std::mt19937 rng(100u + degree);
    for (std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{8}, std::size_t{17}, std::size_t{64},
                              std::size_t{101}}) {
      std::vector<Eigen::Vector3d> r(count), B(count);
      for (auto& p : r) p = DrawLeo(rng);
      const Eigen::Vector3d special[] = {{0.0, 0.0, 7000e3}, {0.0, 0.0, -7000e3}, {7000e3, 0.0, 0.0},
                                         {0.0, -7000e3, 0.0}, {5000e3, 5000e3, -0.0}, {-4000e3, 6000e3, 0.0},
                                         {-7000e3, -0.0, -0.0}};
      for (std::size_t i = 0; i < std::min(count, std::size(special)); ++i) r[i] = special[i];
      field.FieldEcefBatch(r, B);
      std::vector<double> x(count), y(count), z(count), bx(count), by(count), bz(count);
      for (std::size_t i = 0; i < count; ++i) {
        x[i] = r[i].x();
        y[i] = r[i].y();
        z[i] = r[i].z();
      }
      field.FieldEcefBatch(count, x.data(), y.data(), z.data(), bx.data(), by.data(), bz.data());
      for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector3d single = field.FieldEcef(r[i]);
        for (int k = 0; k < 3; ++k) {
          EXPECT_EQ(bits(B[i][k]), bits(single[k])) << "degree " << degree << " i " << i << " axis " << k << ": "
                                                    << B[i][k] << " vs " << single[k];
        }
        EXPECT_EQ(bits(bx[i]), bits(single.x())) << "degree " << degree << " i " << i;
        EXPECT_EQ(bits(by[i]), bits(single.y())) << "degree " << degree << " i " << i;
        EXPECT_EQ(bits(bz[i]), bits(single.z())) << "degree " << degree << " i " << i;
      }
    }
  }
}

// The two compiled copies of the batch kernel (fieldmodels/column_sweep.hpp: baseline SSE2 and AVX2,
// the second without FMA) against each other, bit for bit, on every output lane. Truth: invariant
// (the same IEEE operations in the same order on each lane; the instruction set only changes how
// many lanes one instruction carries). The test above checks whichever copy the CPU picks against
// the single-point evaluation; this one checks the copy it does not pick too. Skipped on a CPU
// without AVX2, where only the baseline copy ever runs.
TEST(FieldPhysics, BatchKernelCopiesForEachInstructionSetGiveTheSameBits) {
  if (!field_kernel::CpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2: only the baseline kernel runs";
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  constexpr int W = field_kernel::kBatchLanes;
  for (int degree = 1; degree <= 13; ++degree) {
    const SphericalHarmonicField field(Igrf14()->At(2023.7), degree);
    const field_kernel::KernelTables tables = field.kernel_tables();
    std::mt19937 rng(300u + degree);
    for (int block = 0; block < 64; ++block) {
      double x[W], y[W], z[W];
      for (int l = 0; l < W; ++l) {
        const Eigen::Vector3d r = DrawLeo(rng);
        x[l] = r.x();
        y[l] = r.y();
        z[l] = r.z();
      }
      if (block == 0) {  // both poles and the equatorial plane with z = ±0
        x[0] = y[0] = 0.0, z[0] = 7000e3;
        x[1] = y[1] = 0.0, z[1] = -7000e3;
        x[2] = 7000e3, y[2] = 0.0, z[2] = -0.0;
      }
      field_kernel::LaneField<W> baseline{}, avx2{};
      field_kernel::BaselineBatchKernel(degree)(tables, x, y, z, baseline);
      field_kernel::Avx2BatchKernel(degree)(tables, x, y, z, avx2);
      for (int l = 0; l < W; ++l) {
        ASSERT_EQ(bits(baseline.B_r[l]), bits(avx2.B_r[l])) << "degree " << degree << " lane " << l;
        ASSERT_EQ(bits(baseline.B_theta[l]), bits(avx2.B_theta[l])) << "degree " << degree << " lane " << l;
        ASSERT_EQ(bits(baseline.B_phi[l]), bits(avx2.B_phi[l])) << "degree " << degree << " lane " << l;
        ASSERT_EQ(bits(baseline.cos_theta[l]), bits(avx2.cos_theta[l]));
        ASSERT_EQ(bits(baseline.sin_phi[l]), bits(avx2.sin_phi[l]));
      }
    }
  }
}

}  // namespace
}  // namespace magsim
