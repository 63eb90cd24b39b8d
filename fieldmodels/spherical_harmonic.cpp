#include "spherical_harmonic.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "constants.hpp"

namespace magsim {
namespace {

// Output of the kernel for W lanes: spherical components plus the geometry needed to rotate them.
template <int W>
struct LaneField {
  double B_r[W], B_theta[W], B_phi[W];
  double cos_theta[W], sin_theta[W], cos_phi[W], sin_phi[W];
};

// The whole evaluation for W points at once. Every inner loop runs over the W lanes so that the
// compiler vectorises across points; W = 1 is the single-point path.
template <int W>
void EvaluateLanes(const SphericalHarmonicField::Tables& tb, const double* x, const double* y, const double* z,
                   LaneField<W>& out) {
  constexpr double a = kGeomagneticReferenceRadius_m;
  const int N = tb.degree;
  double xr[W], yr[W], ar[W];
  for (int l = 0; l < W; ++l) {
    const double rho2 = x[l] * x[l] + y[l] * y[l];
    const double r = std::sqrt(rho2 + z[l] * z[l]);
    const double rho = std::sqrt(rho2);
    const double inv_r = 1.0 / r;
    const bool off_axis = rho > 0.0;
    const double inv_rho = off_axis ? 1.0 / rho : 0.0;
    out.cos_theta[l] = z[l] * inv_r;
    out.sin_theta[l] = rho * inv_r;
    out.cos_phi[l] = off_axis ? x[l] * inv_rho : 1.0;  // on the axis: the basis of longitude 0
    out.sin_phi[l] = y[l] * inv_rho;
    xr[l] = x[l] * inv_r;  // sin θ cos φ
    yr[l] = y[l] * inv_r;  // sin θ sin φ
    ar[l] = a * inv_r;
  }
  // pw[n] = (a/r)^(n+2)
  double pw[kMaxDegree + 1][W];
  for (int l = 0; l < W; ++l) pw[0][l] = ar[l] * ar[l];
  for (int n = 1; n <= N; ++n) {
    for (int l = 0; l < W; ++l) pw[n][l] = pw[n - 1][l] * ar[l];
  }

  double B_r[W] = {}, B_t[W] = {}, B_p[W] = {};
  // C_m + i S_m = (sin θ e^{iφ})^m ;  D_m + i E_m = sin^(m−1) θ e^{imφ}
  double C[W], S[W];
  for (int l = 0; l < W; ++l) {
    C[l] = 1.0;
    S[l] = 0.0;
  }
  for (int m = 0; m <= N; ++m) {
    double D[W], E[W];
    if (m == 0) {
      for (int l = 0; l < W; ++l) D[l] = E[l] = 0.0;
    } else {
      for (int l = 0; l < W; ++l) {
        D[l] = out.cos_phi[l] * C[l] - out.sin_phi[l] * S[l];
        E[l] = out.sin_phi[l] * C[l] + out.cos_phi[l] * S[l];
        const double c_next = C[l] * xr[l] - S[l] * yr[l];
        S[l] = S[l] * xr[l] + C[l] * yr[l];
        C[l] = c_next;
      }
    }
    const int base = tb.offset[m] - m;  // index of (n, m) is base + n
    double Q1[W], Q2[W], dQ1[W], dQ2[W];
    double Gr[W] = {}, Hr[W] = {}, Gt[W] = {}, Ht[W] = {}, Gd[W] = {}, Hd[W] = {};
    for (int l = 0; l < W; ++l) {
      Q1[l] = tb.q_mm[m];
      dQ1[l] = 0.0;
      Q2[l] = dQ2[l] = 0.0;
    }
    const int n_first = std::max(m, 1);
    if (m == 0) {
      // n = 0 seeds the recursion (Q_0^0 = 1) but carries no coefficient.
      for (int l = 0; l < W; ++l) {
        Q2[l] = Q1[l];
        dQ2[l] = dQ1[l];
        Q1[l] = out.cos_theta[l];  // Q_1^0 = cos θ
        dQ1[l] = 1.0;
      }
    }
    for (int n = n_first; n <= N; ++n) {
      const int k = base + n;
      if (n > n_first) {
        const double al = tb.alpha[k], be = tb.beta[k];
        for (int l = 0; l < W; ++l) {
          const double t = out.cos_theta[l];
          const double q = al * t * Q1[l] - be * Q2[l];
          const double dq = al * (Q1[l] + t * dQ1[l]) - be * dQ2[l];
          Q2[l] = Q1[l];
          dQ2[l] = dQ1[l];
          Q1[l] = q;
          dQ1[l] = dq;
        }
      }
      const double g = tb.g[k], h = tb.h[k], gr = tb.g_np1[k], hr = tb.h_np1[k];
      for (int l = 0; l < W; ++l) {
        const double wq = pw[n][l] * Q1[l];
        const double wdq = pw[n][l] * dQ1[l];
        Gr[l] += wq * gr;
        Hr[l] += wq * hr;
        Gt[l] += wq * g;
        Ht[l] += wq * h;
        Gd[l] += wdq * g;
        Hd[l] += wdq * h;
      }
    }
    const double md = m;
    for (int l = 0; l < W; ++l) {
      B_r[l] += Gr[l] * C[l] + Hr[l] * S[l];
      B_t[l] -= md * out.cos_theta[l] * (Gt[l] * D[l] + Ht[l] * E[l]) -
                out.sin_theta[l] * (Gd[l] * C[l] + Hd[l] * S[l]);
      B_p[l] += md * (Gt[l] * E[l] - Ht[l] * D[l]);
    }
  }
  for (int l = 0; l < W; ++l) {
    out.B_r[l] = B_r[l];
    out.B_theta[l] = B_t[l];
    out.B_phi[l] = B_p[l];
  }
}

// Spherical (r̂, θ̂, φ̂) components → ECEF.
inline void ToEcef(double B_r, double B_t, double B_p, double ct, double st, double cp, double sp, double& Bx,
                   double& By, double& Bz) {
  const double B_rho = B_r * st + B_t * ct;  // cylindrical radial component
  Bx = B_rho * cp - B_p * sp;
  By = B_rho * sp + B_p * cp;
  Bz = B_r * ct - B_t * st;
}

constexpr int kBatchLanes = 8;

}  // namespace

SphericalHarmonicField::SphericalHarmonicField(const GaussCoefficients& c, int degree) : degree_(degree) {
  assert(degree >= 1 && degree <= c.degree && degree <= kMaxDegree);
  Tables& tb = tables_;
  tb.degree = degree;
  tb.offset.resize(degree + 1);
  int size = 0;
  for (int m = 0; m <= degree; ++m) {
    tb.offset[m] = size;
    size += degree - m + 1;
  }
  for (auto* v : {&tb.g, &tb.h, &tb.g_np1, &tb.h_np1, &tb.alpha, &tb.beta}) v->assign(size, 0.0);
  tb.q_mm.assign(degree + 1, 1.0);
  for (int m = 2; m <= degree; ++m) tb.q_mm[m] = tb.q_mm[m - 1] * std::sqrt((2.0 * m - 1.0) / (2.0 * m));
  for (int m = 0; m <= degree; ++m) {
    for (int n = std::max(m, 1); n <= degree; ++n) {
      const int k = tb.offset[m] + n - m;
      tb.g[k] = c.g(n, m) * kTeslaPerNanotesla;
      tb.h[k] = c.h(n, m) * kTeslaPerNanotesla;
      tb.g_np1[k] = (n + 1) * tb.g[k];
      tb.h_np1[k] = (n + 1) * tb.h[k];
      if (n > m) {
        const double nn = n, mm = m;
        const double denom = std::sqrt(nn * nn - mm * mm);
        tb.alpha[k] = (2.0 * nn - 1.0) / denom;
        tb.beta[k] = std::sqrt((nn - 1.0) * (nn - 1.0) - mm * mm) / denom;
      }
    }
  }
}

Eigen::Vector3d SphericalHarmonicField::FieldEcef(const Eigen::Vector3d& r_E_m) const {
  LaneField<1> f;
  EvaluateLanes<1>(tables_, &r_E_m.x(), &r_E_m.y(), &r_E_m.z(), f);
  Eigen::Vector3d B_E;
  ToEcef(f.B_r[0], f.B_theta[0], f.B_phi[0], f.cos_theta[0], f.sin_theta[0], f.cos_phi[0], f.sin_phi[0], B_E.x(),
         B_E.y(), B_E.z());
  return B_E;
}

SphericalField SphericalHarmonicField::FieldSpherical(const Eigen::Vector3d& r_E_m) const {
  LaneField<1> f;
  EvaluateLanes<1>(tables_, &r_E_m.x(), &r_E_m.y(), &r_E_m.z(), f);
  return {f.B_r[0], f.B_theta[0], f.B_phi[0]};
}

void SphericalHarmonicField::FieldEcefBatch(std::size_t count, const double* x, const double* y, const double* z,
                                            double* Bx, double* By, double* Bz) const {
  constexpr int W = kBatchLanes;
  LaneField<W> f;
  double px[W], py[W], pz[W];
  for (std::size_t start = 0; start < count; start += W) {
    const std::size_t lanes = std::min<std::size_t>(W, count - start);
    for (int l = 0; l < W; ++l) {
      // A short final block repeats its last point so every lane holds a valid position.
      const std::size_t i = start + std::min<std::size_t>(l, lanes - 1);
      px[l] = x[i];
      py[l] = y[i];
      pz[l] = z[i];
    }
    EvaluateLanes<W>(tables_, px, py, pz, f);
    for (std::size_t l = 0; l < lanes; ++l) {
      ToEcef(f.B_r[l], f.B_theta[l], f.B_phi[l], f.cos_theta[l], f.sin_theta[l], f.cos_phi[l], f.sin_phi[l],
             Bx[start + l], By[start + l], Bz[start + l]);
    }
  }
}

void SphericalHarmonicField::FieldEcefBatch(std::span<const Eigen::Vector3d> r_E_m,
                                            std::span<Eigen::Vector3d> B_E_T) const {
  assert(r_E_m.size() == B_E_T.size());
  constexpr int W = kBatchLanes;
  double x[W], y[W], z[W], bx[W], by[W], bz[W];
  for (std::size_t start = 0; start < r_E_m.size(); start += W) {
    const std::size_t lanes = std::min<std::size_t>(W, r_E_m.size() - start);
    for (std::size_t l = 0; l < lanes; ++l) {
      x[l] = r_E_m[start + l].x();
      y[l] = r_E_m[start + l].y();
      z[l] = r_E_m[start + l].z();
    }
    FieldEcefBatch(lanes, x, y, z, bx, by, bz);
    for (std::size_t l = 0; l < lanes; ++l) B_E_T[start + l] = Eigen::Vector3d(bx[l], by[l], bz[l]);
  }
}

}  // namespace magsim
