// The paper's closed forms — Eq. 13 (dipole), Eq. 14 (centered dipole), Eq. 16 (quadrupole),
// Eq. 17 (octupole) — against the production evaluator truncated by kind. The closed forms are
// written here from the paper; the evaluator is the general expansion. This is a check of the
// printed equations as much as of the code.
//
// Normalisation (worked out from Eqs. 6, 8–10 and confirmed by the tests below): the closed forms
// are in the paper's Gauss-normalised coefficients g^{n,m} = S_{n,m} g_n^m, h^{n,m} = S_{n,m} h_n^m
// (Eq. 10), because their θ-dependences are the Gauss-normalised P^{n,m} of Eq. 6, e.g.
// P^{2,0} = cos²θ − 1/3 = ½(cos 2θ + 1/3), P^{3,1} = sin θ (cos²θ − 1/5) = ½ sin θ (cos 2θ + 3/5).
// With the Schmidt (file) coefficients they hold only for n = 1, where S_{1,0} = S_{1,1} = 1:
// Eqs. 13 and 14 are then valid in either normalisation; Eqs. 16 and 17 need S_{2,m}, S_{3,m}
// (S_{2,0} = 3/2, S_{2,1} = √3, S_{2,2} = √3/2, S_{3,0} = 5/2, S_{3,1} = √(75/8), S_{3,2} = √15/2,
// S_{3,3} = √(5/8)).
//
// Printed text vs the expansion (Navabi & Barati 2017, the source paper's text; each item is
// demonstrated by PrintedTextDiffersExactlyWhereListed below, each coefficient on its own):
//   Eq. 16 B_θ, g21/h21 term: printed +(g21 cos φ + h21 sin φ) cos 2θ, correct −(…) cos 2θ.
//   Eq. 16 B_φ, g22/h22 term: printed −2(g22 sin 2φ − h22 cos 2φ) sin θ, correct +2(…) sin θ.
//   Eq. 17 B_r, g31/h31 term: printed ½(…) sin θ (cos 2θ − 3/5), correct (cos 2θ + 3/5).
//   Eq. 17 B_θ (inside −3(a/r)^5[…]): g30 term printed +½ g30 sin θ (cos 2θ − 3/5), correct
//          −½ g30 sin θ (cos 2θ + 3/5); g31/h31 term printed (cos 2θ − 2/5), correct (cos 2θ − 7/15);
//          g32/h32 term printed (cos 2θ − 1/3), correct (cos 2θ + 1/3).
//   Eq. 17 B_φ, last term: printed (g33 sin 3φ + h33 cos 3φ), correct (g33 sin 3φ − h33 cos 3φ)
//          (the misprint listed in docs/conventions.md).
// Every other term of Eqs. 13, 14, 16, 17 agrees with the expansion as printed.
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "fieldmodels/spherical_harmonic.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

// Closed form and expansion are two exact expressions of the same polynomial in cos θ, sin θ,
// cos mφ, sin mφ; in double precision they agree to ~1e-15 of |B|. 1e-9 (the brief's bound) is far
// below any real discrepancy (a wrong term changes B by ≳ 1e-4 of |B|).
constexpr double kTolRelative = 1e-9;
// A printed term counts as "different" when it moves B by more than this fraction of |B| for a
// single unit coefficient (real discrepancies are O(1) there).
constexpr double kDiscrepancyRelative = 1e-3;
constexpr int kTrials = 300;

// S_{n,m} by paper Eq. 8 with the double factorial (see gauss_recursion_test for why).
double S(int n, int m) {
  double df = 1.0;
  for (int i = 2 * n - 1; i > 1; i -= 2) df *= i;
  return std::sqrt((m == 0 ? 1.0 : 2.0) * std::tgamma(n - m + 1.0) / std::tgamma(n + m + 1.0)) * df /
         std::tgamma(n - m + 1.0);
}

// Gauss-normalised coefficients g^{n,m}, h^{n,m} (Eq. 10) of degrees ≤ 3, in nT.
struct GaussNormalised {
  double g[4][4]{}, h[4][4]{};
};
GaussNormalised Normalise(const GaussCoefficients& c, bool apply_S = true) {
  GaussNormalised out;
  for (int n = 1; n <= std::min(3, c.degree); ++n) {
    for (int m = 0; m <= n; ++m) {
      const double s = apply_S ? S(n, m) : 1.0;
      out.g[n][m] = s * c.g(n, m);
      out.h[n][m] = s * c.h(n, m);
    }
  }
  return out;
}

enum class Form { kCorrected, kAsPrinted };

struct Sph {
  double r{0}, t{0}, p{0};  // B_r, B_θ, B_φ [nT]
  Sph operator+(const Sph& o) const { return {r + o.r, t + o.t, p + o.p}; }
};

// Eq. 13 (identical as printed and corrected).
Sph Eq13Dipole(const GaussNormalised& k, double rho, double th, double ph) {
  const double r3 = rho * rho * rho, c = std::cos(th), s = std::sin(th);
  const double C11 = k.g[1][1] * std::cos(ph) + k.h[1][1] * std::sin(ph);
  return {2.0 * r3 * (k.g[1][0] * c + C11 * s), r3 * (k.g[1][0] * s - C11 * c),
          r3 * (k.g[1][1] * std::sin(ph) - k.h[1][1] * std::cos(ph))};
}

// Eq. 14.
Sph Eq14CenteredDipole(const GaussNormalised& k, double rho, double th) {
  const double r3 = rho * rho * rho;
  return {2.0 * r3 * k.g[1][0] * std::cos(th), r3 * k.g[1][0] * std::sin(th), 0.0};
}

// The n = 2 part of Eq. 16 (B^Quadrupole − B^Dipole).
Sph Eq16Degree2(const GaussNormalised& k, double rho, double th, double ph, Form form) {
  const double r4 = rho * rho * rho * rho, c = std::cos(th), s = std::sin(th);
  const double c2 = std::cos(2 * th), s2 = std::sin(2 * th);
  const double C21 = k.g[2][1] * std::cos(ph) + k.h[2][1] * std::sin(ph);
  const double C22 = k.g[2][2] * std::cos(2 * ph) + k.h[2][2] * std::sin(2 * ph);
  const double S21 = k.g[2][1] * std::sin(ph) - k.h[2][1] * std::cos(ph);
  const double S22 = k.g[2][2] * std::sin(2 * ph) - k.h[2][2] * std::cos(2 * ph);
  const bool printed = form == Form::kAsPrinted;
  Sph b;
  b.r = 3.0 * r4 * (0.5 * k.g[2][0] * (c2 + 1.0 / 3.0) + 0.5 * C21 * s2 + 0.5 * C22 * (1.0 - c2));
  b.t = r4 * (k.g[2][0] * s2 + (printed ? +1.0 : -1.0) * C21 * c2 - C22 * s2);
  b.p = r4 * (S21 * c + (printed ? -2.0 : +2.0) * S22 * s);
  return b;
}

// The n = 3 part of Eq. 17 (B^Octupole − B^Quadrupole).
Sph Eq17Degree3(const GaussNormalised& k, double rho, double th, double ph, Form form) {
  const double r5 = rho * rho * rho * rho * rho, c = std::cos(th), s = std::sin(th);
  const double c2 = std::cos(2 * th), s2 = std::sin(2 * th);
  const double C31 = k.g[3][1] * std::cos(ph) + k.h[3][1] * std::sin(ph);
  const double C32 = k.g[3][2] * std::cos(2 * ph) + k.h[3][2] * std::sin(2 * ph);
  const double C33 = k.g[3][3] * std::cos(3 * ph) + k.h[3][3] * std::sin(3 * ph);
  const double S31 = k.g[3][1] * std::sin(ph) - k.h[3][1] * std::cos(ph);
  const double S32 = k.g[3][2] * std::sin(2 * ph) - k.h[3][2] * std::cos(2 * ph);
  const double g30 = k.g[3][0];
  Sph b;
  if (form == Form::kCorrected) {
    const double S33 = k.g[3][3] * std::sin(3 * ph) - k.h[3][3] * std::cos(3 * ph);
    b.r = 4.0 * r5 *
          (0.5 * g30 * c * (c2 - 0.2) + 0.5 * C31 * s * (c2 + 0.6) + 0.5 * C32 * c * (1.0 - c2) +
           0.5 * C33 * s * (1.0 - c2));
    b.t = -3.0 * r5 *
          (-0.5 * g30 * s * (c2 + 0.6) + 0.5 * C31 * c * (c2 - 7.0 / 15.0) + 0.5 * C32 * s * (c2 + 1.0 / 3.0) +
           0.5 * C33 * c * (1.0 - c2));
    b.p = r5 * (0.5 * S31 * (c2 + 0.6) + S32 * s2 + 1.5 * S33 * (1.0 - c2));
  } else {
    const double S33_printed = k.g[3][3] * std::sin(3 * ph) + k.h[3][3] * std::cos(3 * ph);
    b.r = 4.0 * r5 *
          (0.5 * g30 * c * (c2 - 0.2) + 0.5 * C31 * s * (c2 - 0.6) + 0.5 * C32 * c * (1.0 - c2) +
           0.5 * C33 * s * (1.0 - c2));
    b.t = -3.0 * r5 *
          (0.5 * g30 * s * (c2 - 0.6) + 0.5 * C31 * c * (c2 - 0.4) + 0.5 * C32 * s * (c2 - 1.0 / 3.0) +
           0.5 * C33 * c * (1.0 - c2));
    b.p = r5 * (0.5 * S31 * (c2 + 0.6) + S32 * s2 + 1.5 * S33_printed * (1.0 - c2));
  }
  return b;
}

Sph ClosedForm(FieldKind kind, const GaussNormalised& k, double rho, double th, double ph, Form form) {
  switch (kind) {
    case FieldKind::kCenteredDipole: return Eq14CenteredDipole(k, rho, th);
    case FieldKind::kDipole: return Eq13Dipole(k, rho, th, ph);
    case FieldKind::kQuadrupole: return Eq13Dipole(k, rho, th, ph) + Eq16Degree2(k, rho, th, ph, form);
    case FieldKind::kOctupole:
      return Eq13Dipole(k, rho, th, ph) + Eq16Degree2(k, rho, th, ph, form) + Eq17Degree3(k, rho, th, ph, form);
    default: throw std::logic_error("no closed form");
  }
}

struct Point {
  double r, theta, phi;
  Eigen::Vector3d r_E() const {
    return {r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta)};
  }
};

Point DrawPoint(std::mt19937& rng) {
  // Whole sphere except the exact poles (there the evaluator's θ̂/φ̂ basis is a convention).
  std::uniform_real_distribution<double> radius(6371e3, 8000e3), cos_theta(-0.999999, 0.999999), lon(-kPi, kPi);
  return {radius(rng), std::acos(cos_theta(rng)), lon(rng)};
}

double Norm(const Sph& b) { return std::sqrt(b.r * b.r + b.t * b.t + b.p * b.p); }
Sph ToNt(const SphericalField& B) {
  return {B.B_r_T * kNanoteslaPerTesla, B.B_theta_T * kNanoteslaPerTesla, B.B_phi_T * kNanoteslaPerTesla};
}

// Compares the production kind with the closed form at random points and dates of one model.
void CompareKind(FieldKind kind, const std::string& file, double year_from, double year_to, unsigned seed) {
  auto model = LoadModel(magsim_test::DataFile(file));
  GeomagneticField field(model, kind);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> year(year_from, year_to);
  for (int trial = 0; trial < kTrials; ++trial) {
    const double t = year(rng);
    field.SetDecimalYear(t);
    const GaussNormalised k = Normalise(model->At(t));
    const Point p = DrawPoint(rng);
    const Sph expansion = ToNt(field.evaluator().FieldSpherical(p.r_E()));
    const Sph closed = ClosedForm(kind, k, kGeomagneticReferenceRadius_m / p.r, p.theta, p.phi, Form::kCorrected);
    const double tol = kTolRelative * Norm(closed);
    ASSERT_NEAR(expansion.r, closed.r, tol) << FieldKindName(kind) << " t=" << t << " theta=" << p.theta;
    ASSERT_NEAR(expansion.t, closed.t, tol) << FieldKindName(kind) << " t=" << t << " theta=" << p.theta;
    ASSERT_NEAR(expansion.p, closed.p, tol) << FieldKindName(kind) << " t=" << t << " theta=" << p.theta;
  }
}

TEST(FieldClosedForms, DipoleKindIsEq13) {
  // Truth: closed form, paper Eq. 13 (n = 1: g10, g11, h11).
  CompareKind(FieldKind::kDipole, "igrf/IGRF14.SHC", 1900.0, 2030.0, 1u);
  CompareKind(FieldKind::kDipole, "wmm/WMM2020.COF", 2020.0, 2025.0, 2u);
}

TEST(FieldClosedForms, CenteredDipoleKindIsEq14) {
  // Truth: closed form, paper Eq. 14 (g10 only; B_φ = 0).
  CompareKind(FieldKind::kCenteredDipole, "igrf/IGRF14.SHC", 1900.0, 2030.0, 3u);
  CompareKind(FieldKind::kCenteredDipole, "igrf/IGRF12.SHC", 1900.0, 2020.0, 4u);
}

TEST(FieldClosedForms, QuadrupoleKindIsEq16Corrected) {
  // Truth: closed form, paper Eq. 16 with its two sign misprints corrected (see the file header).
  CompareKind(FieldKind::kQuadrupole, "igrf/IGRF14.SHC", 1900.0, 2030.0, 5u);
  CompareKind(FieldKind::kQuadrupole, "wmm/WMM2025.COF", 2025.0, 2030.0, 6u);
}

TEST(FieldClosedForms, OctupoleKindIsEq17Corrected) {
  // Truth: closed form, paper Eq. 17 with the h33 sign (and the further text errors) corrected.
  CompareKind(FieldKind::kOctupole, "igrf/IGRF14.SHC", 1900.0, 2030.0, 7u);
  CompareKind(FieldKind::kOctupole, "igrf/IGRF12.SHC", 1900.0, 2020.0, 8u);
}

TEST(FieldClosedForms, DipoleFormsHoldInEitherNormalisationButNotDegree2And3) {
  // Truth: Eq. 8 gives S_{1,0} = S_{1,1} = 1 exactly, so Eqs. 13/14 need no conversion; for n = 2, 3
  // the closed forms with Schmidt (file) coefficients in place of Eq. 10's g^{n,m} miss the
  // expansion by O(10 %) — the closed forms are in Gauss normalisation.
  EXPECT_NEAR(S(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(S(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(S(2, 0), 1.5, 1e-15);
  EXPECT_NEAR(S(2, 1), std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(S(2, 2), std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(S(3, 0), 2.5, 1e-15);
  EXPECT_NEAR(S(3, 1), std::sqrt(75.0 / 8.0), 1e-14);
  EXPECT_NEAR(S(3, 2), std::sqrt(15.0) / 2.0, 1e-14);
  EXPECT_NEAR(S(3, 3), std::sqrt(5.0 / 8.0), 1e-14);

  auto model = LoadModel(magsim_test::DataFile("igrf/IGRF14.SHC"));
  GeomagneticField octupole(model, FieldKind::kOctupole);
  octupole.SetDecimalYear(2020.0);
  const GaussNormalised schmidt = Normalise(model->At(2020.0), /*apply_S=*/false);
  std::mt19937 rng(9u);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const Point p = DrawPoint(rng);
    const Sph expansion = ToNt(octupole.evaluator().FieldSpherical(p.r_E()));
    const Sph wrong = ClosedForm(FieldKind::kOctupole, schmidt, kGeomagneticReferenceRadius_m / p.r, p.theta, p.phi,
                                 Form::kCorrected);
    const Sph d{wrong.r - expansion.r, wrong.t - expansion.t, wrong.p - expansion.p};
    worst = std::max(worst, Norm(d) / Norm(expansion));
  }
  EXPECT_GT(worst, 0.02) << "Schmidt coefficients in Eq. 17 should not reproduce the expansion";
}

// One coefficient of degree ≤ 3 set to 1000 nT (Schmidt), all others zero.
GaussCoefficients Single(int n, int m, bool is_h) {
  GaussCoefficients c(3);
  (is_h ? c.h_nT : c.g_nT)[TriangularIndex(n, m)] = 1000.0;
  return c;
}

TEST(FieldClosedForms, PrintedEq17H33SignIsWrong) {
  // Truth: general expansion (production evaluator, itself pinned by gauss_recursion_test and the
  // WMM official values). With only h33 ≠ 0 the printed Eq. 17 B_φ is the negative of the
  // expansion's; the corrected (g33 sin 3φ − h33 cos 3φ) matches. With real coefficients
  // (IGRF14 2020, h33 = −542.52 nT) the printed form is off by up to ~3 (a/r)^5 S33 |h33| ≈ 1300 nT.
  const GaussCoefficients c = Single(3, 3, /*is_h=*/true);
  const SphericalHarmonicField expansion(c, 3);
  const GaussNormalised k = Normalise(c);
  std::mt19937 rng(10u);
  for (int trial = 0; trial < 50; ++trial) {
    const Point p = DrawPoint(rng);
    const double rho = kGeomagneticReferenceRadius_m / p.r;
    const Sph e = ToNt(expansion.FieldSpherical(p.r_E()));
    const Sph printed = Eq17Degree3(k, rho, p.theta, p.phi, Form::kAsPrinted);
    const Sph corrected = Eq17Degree3(k, rho, p.theta, p.phi, Form::kCorrected);
    EXPECT_NEAR(corrected.p, e.p, kTolRelative * Norm(e));
    EXPECT_NEAR(printed.p, -e.p, kTolRelative * Norm(e));  // exactly the sign of the h33 term
  }

  auto model = LoadModel(magsim_test::DataFile("igrf/IGRF14.SHC"));
  GeomagneticField octupole(model, FieldKind::kOctupole);
  octupole.SetDecimalYear(2020.0);
  const GaussNormalised real = Normalise(model->At(2020.0));
  double worst_nT = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Point p = DrawPoint(rng);
    const double rho = kGeomagneticReferenceRadius_m / p.r;
    const Sph e = ToNt(octupole.evaluator().FieldSpherical(p.r_E()));
    const Sph printed_phi = Eq13Dipole(real, rho, p.theta, p.phi) + Eq16Degree2(real, rho, p.theta, p.phi, Form::kCorrected) +
                            Eq17Degree3(real, rho, p.theta, p.phi, Form::kAsPrinted);
    worst_nT = std::max(worst_nT, std::fabs(printed_phi.p - e.p));
  }
  EXPECT_GT(worst_nT, 100.0) << "the printed h33 sign should visibly change B_phi";
}

TEST(FieldClosedForms, PrintedTextDiffersExactlyWhereListed) {
  // Truth: general expansion (production evaluator). For every single Schmidt coefficient of
  // degree 2 and 3 and every component, the closed form as printed in the paper text agrees with the
  // expansion except for exactly the (coefficient, component) pairs listed in the file header; the
  // corrected closed forms agree everywhere.
  enum Comp { kR, kT, kP };
  // {n, m, is_h, component} where the printed text is wrong.
  const std::set<std::tuple<int, int, bool, int>> wrong = {
      {2, 1, false, kT}, {2, 1, true, kT},  {2, 2, false, kP}, {2, 2, true, kP},  // Eq. 16
      {3, 1, false, kR}, {3, 1, true, kR},                                         // Eq. 17 B_r
      {3, 0, false, kT}, {3, 1, false, kT}, {3, 1, true, kT},  {3, 2, false, kT},
      {3, 2, true, kT},                                                            // Eq. 17 B_θ
      {3, 3, true, kP},                                                            // Eq. 17 B_φ (h33)
  };
  std::mt19937 rng(11u);
  for (int n = 2; n <= 3; ++n) {
    for (int m = 0; m <= n; ++m) {
      for (bool is_h : {false, true}) {
        if (is_h && m == 0) continue;
        const GaussCoefficients c = Single(n, m, is_h);
        const SphericalHarmonicField expansion(c, 3);
        const GaussNormalised k = Normalise(c);
        double worst_printed[3] = {0, 0, 0}, worst_corrected = 0.0;
        for (int trial = 0; trial < 100; ++trial) {
          const Point p = DrawPoint(rng);
          const double rho = kGeomagneticReferenceRadius_m / p.r;
          const Sph e = ToNt(expansion.FieldSpherical(p.r_E()));
          const Sph pr = n == 2 ? Eq16Degree2(k, rho, p.theta, p.phi, Form::kAsPrinted)
                                : Eq17Degree3(k, rho, p.theta, p.phi, Form::kAsPrinted);
          const Sph co = n == 2 ? Eq16Degree2(k, rho, p.theta, p.phi, Form::kCorrected)
                                : Eq17Degree3(k, rho, p.theta, p.phi, Form::kCorrected);
          const double scale = Norm(e);
          worst_printed[kR] = std::max(worst_printed[kR], std::fabs(pr.r - e.r) / scale);
          worst_printed[kT] = std::max(worst_printed[kT], std::fabs(pr.t - e.t) / scale);
          worst_printed[kP] = std::max(worst_printed[kP], std::fabs(pr.p - e.p) / scale);
          worst_corrected = std::max(worst_corrected, Norm({co.r - e.r, co.t - e.t, co.p - e.p}) / scale);
        }
        const std::string what = std::string(is_h ? "h" : "g") + std::to_string(n) + std::to_string(m);
        EXPECT_LE(worst_corrected, kTolRelative) << what;
        for (int comp : {kR, kT, kP}) {
          const bool expect_wrong = wrong.count({n, m, is_h, comp}) > 0;
          if (expect_wrong) {
            EXPECT_GT(worst_printed[comp], kDiscrepancyRelative) << what << " component " << comp;
          } else {
            EXPECT_LE(worst_printed[comp], kTolRelative) << what << " component " << comp;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace magsim
