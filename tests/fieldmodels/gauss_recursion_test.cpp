// The production evaluator (Schmidt functions, Cartesian recursion) against an independent
// implementation of the paper's Gauss-normalised formulation, written here from the paper only:
//   Eqs. 6–7  Gauss-normalised P^{n,m}(θ) and dP^{n,m}/dθ by their recursions in n,
//   Eq. 9     the factors S_{n,m} (recursion), Eq. 10 g^{n,m} = S_{n,m} g_n^m, h^{n,m} = S_{n,m} h_n^m,
//   Eq. 12    B_r, B_θ, B_φ as the direct double sum (with the 1/sin θ of B_φ, hence θ kept away
//             from the poles), powers by std::pow, trigonometry by std::cos/std::sin.
// Both implement B = −∇V of the same potential, so any difference is an error in one of them.
// The reference radius is a = 6371.2 km (the paper's "R_e"; docs/conventions.md "Constants").
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fieldmodels/coefficient_files.hpp"
#include "core/constants.hpp"
#include "fieldmodels/spherical_harmonic.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

constexpr int kN = 13;  // highest degree of IGRF-12/13/14
// Two correct double-precision evaluations of sums of ~200 terms of size ≤ |B| agree to ~1e-13 of
// |B|; 1e-9 (the brief's bound) leaves room for the paper recursion's own rounding and would still
// catch any wrong coefficient, sign or normalisation (those are ≥ 1e-6 of |B| even at degree 13).
constexpr double kTolRelative = 1e-9;
// Schmidt functions are bounded by 1; two recursions of ≤ 13 steps agree to a few 1e-15.
constexpr double kTolLegendre = 1e-12;
constexpr int kTrialsPerModel = 150;
// Eq. 12 divides by sin θ: stay ≥ 0.5° from the poles (there 1/sin θ ≤ 115, harmless).
constexpr double kMinPoleDistance_rad = 0.5 * kDegToRad;

struct GaussTables {
  double P[kN + 1][kN + 1]{};   // P^{n,m}(θ), paper Eq. 6
  double dP[kN + 1][kN + 1]{};  // ∂P^{n,m}/∂θ, paper Eq. 7
};

// Paper Eqs. 6 and 7. P^{n−2,m} with m > n − 2 does not exist and is taken as 0 (its factor K^{n,m}
// vanishes for m = n − 1 anyway).
GaussTables GaussNormalisedLegendre(double theta) {
  GaussTables t;
  const double c = std::cos(theta), s = std::sin(theta);
  t.P[0][0] = 1.0;
  t.dP[0][0] = 0.0;
  for (int n = 1; n <= kN; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (m == n) {
        t.P[n][n] = s * t.P[n - 1][n - 1];
        t.dP[n][n] = s * t.dP[n - 1][n - 1] + c * t.P[n - 1][n - 1];
      } else {
        const double K = n == 1 ? 0.0 : ((n - 1.0) * (n - 1.0) - m * m) / ((2.0 * n - 1.0) * (2.0 * n - 3.0));
        const double P2 = (n >= 2 && m <= n - 2) ? t.P[n - 2][m] : 0.0;
        const double dP2 = (n >= 2 && m <= n - 2) ? t.dP[n - 2][m] : 0.0;
        t.P[n][m] = c * t.P[n - 1][m] - K * P2;
        t.dP[n][m] = c * t.dP[n - 1][m] - s * t.P[n - 1][m] - K * dP2;
      }
    }
  }
  return t;
}

// Paper Eq. 9.
struct SFactors {
  double S[kN + 1][kN + 1]{};
  SFactors() {
    S[0][0] = 1.0;
    for (int n = 1; n <= kN; ++n) {
      S[n][0] = S[n - 1][0] * (2.0 * n - 1.0) / n;
      for (int m = 1; m <= n; ++m) {
        const double delta_m1 = m == 1 ? 1.0 : 0.0;
        S[n][m] = S[n][m - 1] * std::sqrt((n - m + 1.0) * (delta_m1 + 1.0) / (n + m));
      }
    }
  }
};
const SFactors kS;

// Paper Eq. 12 with Eq. 10 coefficients, degrees 1..N, result in nT.
struct SphericalField_nT {
  double r{0}, theta{0}, phi{0};
};
SphericalField_nT PaperEq12(const GaussCoefficients& c, int N, double r, double theta, double phi) {
  const GaussTables t = GaussNormalisedLegendre(theta);
  const double ratio = kGeomagneticReferenceRadius_m / r;
  SphericalField_nT B;
  double sum_phi = 0.0;
  for (int n = 1; n <= N; ++n) {
    const double p = std::pow(ratio, n + 2);
    double sr = 0.0, st = 0.0, sp = 0.0;
    for (int m = 0; m <= n; ++m) {
      const double g = kS.S[n][m] * c.g(n, m), h = kS.S[n][m] * c.h(n, m);  // Eq. 10
      const double cm = std::cos(m * phi), sm = std::sin(m * phi);
      sr += (g * cm + h * sm) * t.P[n][m];
      st += (g * cm + h * sm) * t.dP[n][m];
      sp += (-m * g * sm + m * h * cm) * t.P[n][m];
    }
    B.r += p * (n + 1) * sr;
    B.theta -= p * st;
    sum_phi += p * sp;
  }
  B.phi = -sum_phi / std::sin(theta);
  return B;
}

struct RandomPoint {
  double r, theta, phi;
  Eigen::Vector3d r_E() const {
    return {r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta)};
  }
};

RandomPoint DrawPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> radius(6371e3, 8000e3);
  std::uniform_real_distribution<double> cos_theta(-std::cos(kMinPoleDistance_rad), std::cos(kMinPoleDistance_rad));
  std::uniform_real_distribution<double> longitude(-kPi, kPi);
  return {radius(rng), std::acos(cos_theta(rng)), longitude(rng)};
}

// Runs the comparison for every degree 1..13 at random points and dates of one model file.
void CompareOverModel(const std::string& file, double year_from, double year_to, unsigned seed) {
  const CoefficientModel model = ReadCoefficientFile(magsim_test::DataFile(file));
  ASSERT_EQ(model.max_degree(), kN);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> year(year_from, year_to);
  double worst = 0.0;
  for (int trial = 0; trial < kTrialsPerModel; ++trial) {
    const double t = year(rng);
    const GaussCoefficients c = model.At(t);
    const RandomPoint p = DrawPoint(rng);
    for (int N = 1; N <= kN; ++N) {
      const SphericalHarmonicField evaluator(c, N);
      const SphericalField B = evaluator.FieldSpherical(p.r_E());
      const SphericalField_nT ref = PaperEq12(c, N, p.r, p.theta, p.phi);
      const double dr = B.B_r_T * kNanoteslaPerTesla - ref.r;
      const double dt = B.B_theta_T * kNanoteslaPerTesla - ref.theta;
      const double dp = B.B_phi_T * kNanoteslaPerTesla - ref.phi;
      const double err = std::sqrt(dr * dr + dt * dt + dp * dp);
      const double mag = std::sqrt(ref.r * ref.r + ref.theta * ref.theta + ref.phi * ref.phi);
      ASSERT_GT(mag, 1000.0);  // a real field (nT): guards against comparing two zeros
      worst = std::max(worst, err / mag);
      ASSERT_LE(err, kTolRelative * mag) << file << " t=" << t << " N=" << N << " r=" << p.r << " theta=" << p.theta
                                         << " phi=" << p.phi << " dB_r=" << dr << " dB_theta=" << dt
                                         << " dB_phi=" << dp << " nT";
    }
  }
  std::printf("[%s] worst relative difference paper Eq. 12 vs evaluator: %.3g\n", file.c_str(), worst);
}

TEST(FieldGaussRecursion, IGRF14AllDegreesRandomPointsAndDates) {
  // Truth: independent method (paper Eqs. 6–10, 12, Gauss normalisation).
  CompareOverModel("igrf/IGRF14.SHC", 1900.0, 2030.0, 20240601u);
}

TEST(FieldGaussRecursion, IGRF12AllDegreesRandomPointsAndDates) {
  // Truth: independent method (paper Eqs. 6–10, 12), on the generation the 2017 paper used.
  CompareOverModel("igrf/IGRF12.SHC", 1900.0, 2020.0, 12345u);
}

TEST(FieldGaussRecursion, GaussTimesSEqualsStandardSchmidtFunction) {
  // Truth: the textbook definition of the Schmidt semi-normalised function,
  //   P_n^m(x) = sqrt((2 − δ_m0)(n − m)!/(n + m)!) · P_nm(x),
  // with P_nm the Ferrers function without Condon–Shortley phase (std::assoc_legendre, C++17).
  // Pins Eqs. 6 and 9 together: S_{n,m} P^{n,m} must be the Schmidt function.
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> theta(0.0, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    const double th = theta(rng);
    const GaussTables t = GaussNormalisedLegendre(th);
    for (int n = 1; n <= kN; ++n) {
      for (int m = 0; m <= n; ++m) {
        const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * std::tgamma(n - m + 1.0) / std::tgamma(n + m + 1.0));
        const double schmidt = norm * std::assoc_legendre(n, m, std::cos(th));
        EXPECT_NEAR(kS.S[n][m] * t.P[n][m], schmidt, kTolLegendre) << "n=" << n << " m=" << m << " theta=" << th;
      }
    }
  }
}

// (2n − 1)!!
double DoubleFactorial(int k) {
  double v = 1.0;
  for (int i = k; i > 1; i -= 2) v *= i;
  return v;
}

TEST(FieldGaussRecursion, Eq9RecursionEqualsEq8WithDoubleFactorial) {
  // Truth: closed form. Eq. 8 is the closed form of the Eq. 9 recursion only with the double
  // factorial, S_{n,m} = [(2 − δ_m0)(n − m)!/(n + m)!]^{1/2} (2n − 1)!!/(n − m)! (Wertz 1978, Eq. H-8).
  // The paper prints (2n − 1)! (a misprint): for n ≥ 2 that is (2n − 2)!! times larger, e.g.
  // S_{2,0} would be 3 instead of 3/2 (and Table 1 uses 3/2: g20 −2445.1 → −3667.6).
  for (int n = 1; n <= kN; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double root = std::sqrt((m == 0 ? 1.0 : 2.0) * std::tgamma(n - m + 1.0) / std::tgamma(n + m + 1.0));
      const double eq8 = root * DoubleFactorial(2 * n - 1) / std::tgamma(n - m + 1.0);
      EXPECT_NEAR(kS.S[n][m], eq8, 1e-12 * eq8) << "n=" << n << " m=" << m;
      const double eq8_as_printed = root * std::tgamma(2.0 * n) / std::tgamma(n - m + 1.0);
      if (n >= 2) {
        EXPECT_GT(std::fabs(eq8_as_printed - eq8), 0.5 * eq8) << "n=" << n << " m=" << m;
      }
    }
  }
}

TEST(FieldGaussRecursion, Eq9ReproducesPaperTable1Normalisation) {
  // Truth: the paper's Table 1, columns "2015 Standard" and "2015 Normalized" (IGRF-12 2015,
  // printed to the digits given). Normalised = S_{n,m} × standard within the printing of both.
  struct Entry {
    int n, m;
    double standard;
    int standard_decimals;
    double normalised;
    int normalised_decimals;
  };
  const Entry table[] = {
      {1, 0, -29442, 0, -29442, 0},  {1, 1, -1501, 0, -1501, 0},    {1, 1, 4797.1, 1, 4797.1, 1},
      {2, 0, -2445.1, 1, -3667.6, 1}, {2, 1, 3012.9, 1, 5218.5, 1},  {2, 1, -2845.6, 1, -4928.7, 1},
      {2, 2, 1676.7, 1, 1452.1, 1},  {2, 2, -641.9, 1, -555.9, 1},  {3, 0, 1350.7, 1, 3376.8, 1},
      {3, 1, -2352.3, 1, -7202.4, 1}, {3, 1, -115.3, 1, -353.03, 2}, {3, 2, 1225.6, 1, 2373.4, 1},
      {3, 2, 244.9, 1, 474.25, 2},   {3, 3, 582.0, 1, 460.11, 2},   {3, 3, -538.4, 1, -425.64, 2},
  };
  for (const auto& e : table) {
    const double S = kS.S[e.n][e.m];
    const double tol = S * 0.5 * std::pow(10.0, -e.standard_decimals) + 0.5 * std::pow(10.0, -e.normalised_decimals);
    EXPECT_NEAR(S * e.standard, e.normalised, tol) << "n=" << e.n << " m=" << e.m;
  }
}

}  // namespace
}  // namespace magsim
