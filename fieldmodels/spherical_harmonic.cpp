#include "spherical_harmonic.hpp"
#include "core/check.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>

#include "core/constants.hpp"

namespace magsim {
namespace {

// Output of the kernel for W lanes: spherical components plus the geometry needed to rotate them.
template <int W>
struct LaneField {
  double B_r[W], B_theta[W], B_phi[W];
  double cos_theta[W], sin_theta[W], cos_phi[W], sin_phi[W];
};

// Per-lane geometry: θ, φ as cosines/sines (no trig calls), x/r = sin θ cos φ, y/r = sin θ sin φ, a/r.
template <int W>
inline void SetUpGeometry(const double* x, const double* y, const double* z, LaneField<W>& out, double* xr,
                          double* yr, double* ar) {
  constexpr double a = kGeomagneticReferenceRadius_m;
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
    xr[l] = x[l] * inv_r;
    yr[l] = y[l] * inv_r;
    ar[l] = a * inv_r;
  }
}

// Both sweeps below compute, for each order m, six sums over the degrees n (ρ_n = (a/r)^(n+2),
// Q = Q_n^m, Q' = Q_{n−1}^m, c = √(n² − m²)):
//   Gn, Hn = Σ_n n ρ_n Q g/h      Gt, Ht = Σ_n ρ_n Q g/h      Gc, Hc = Σ_n c ρ_n Q' g/h
// and then, with C_m + i S_m = (sin θ e^{iφ})^m and D_m + i E_m = sin^(m−1) θ e^{imφ},
//   B_r = Σ_m (Gn + Gt) C_m + (Hn + Ht) S_m                         [Σ (n+1) ρ P (g cos + h sin)]
//   B_θ = −Σ_{m≥1} (t Gn − Gc) D_m + (t Hn − Hc) E_m  + sin θ · G0
//   B_φ = Σ_m m (Gt E_m − Ht D_m)
// The B_θ form comes from the Schmidt identity sin θ dP_n^m/dθ = n cos θ P_n^m − c P_{n−1}^m, so that
// dP_n^m/dθ = sin^(m−1) θ (n t Q − c Q'), finite at the poles for m ≥ 1. For m = 0 that identity would
// divide by sin θ, so B_θ uses dP_n^0/dθ = −√(n(n+1)/2) P_n^1 instead: G0 = Σ_n ρ_n k_n g_n^0 Q_n^1.
//
// The degree N is a template parameter: with compile-time trip counts the short loops are unrolled
// and their exits predicted (about 2× faster at degree 13, bench/field_bench.cpp).

// Row sweep, used for single points (W = 1): row by row in n, and within a row over all orders m,
// so the three-term recursion is independent across m, one point's work vectorises across orders,
// and no long dependency chain limits its speed.
template <int W, int N>
void RowSweep(const SphericalHarmonicField::Tables& tb, const double* x, const double* y, const double* z,
                   LaneField<W>& out) {
  double xr[W], yr[W], ar[W];
  SetUpGeometry<W>(x, y, z, out, xr, yr, ar);

  // Three rotating row buffers Q_{n−2}, Q_{n−1}, Q_n. Rows are padded to an even length with zero
  // coefficients so the m loops have no remainder; padding entries stay exactly zero.
  constexpr int kS = SphericalHarmonicField::kRowStride;
  // Entries are zeroed as the rows grow (two orders per row at most) instead of all at once: zeroing
  // whole arrays compiles to `rep stos`, whose start-up cost alone is a third of a degree-1 evaluation.
  double rows[3][kS][W];
  double Gn[kS][W], Hn[kS][W], Gt[kS][W], Ht[kS][W], Gc[kS][W], Hc[kS][W];
  int ready = 0;  // orders [0, ready) of all nine arrays are initialised
  auto prepare = [&](int upto) {
    for (; ready < upto; ++ready) {
      for (int l = 0; l < W; ++l) {
        rows[0][ready][l] = rows[1][ready][l] = rows[2][ready][l] = 0.0;
        Gn[ready][l] = Hn[ready][l] = Gt[ready][l] = Ht[ready][l] = Gc[ready][l] = Hc[ready][l] = 0.0;
      }
    }
  };
  prepare(2);
  double (*Q2)[W] = rows[0];
  double (*Q1)[W] = rows[1];
  double (*Q0)[W] = rows[2];
  for (int l = 0; l < W; ++l) Q1[0][l] = 1.0;  // Q_0^0
  double G0[W] = {};  // Σ ρ_n k_n g_n^0 Q_n^1 (B_θ of m = 0)
  double pw[W];
  for (int l = 0; l < W; ++l) pw[l] = ar[l] * ar[l];
#pragma GCC unroll 16
  for (int n = 1; n <= N; ++n) {
    const int m_end = (n + 2) & ~1;  // n + 1 orders, rounded up to even
    prepare(m_end);
    const double* __restrict alpha = &tb.alpha[n * kS];
    const double* __restrict beta = &tb.beta[n * kS];
    const double* __restrict g = &tb.g[n * kS];
    const double* __restrict h = &tb.h[n * kS];
    const double* __restrict gn = &tb.g_n[n * kS];
    const double* __restrict hn = &tb.h_n[n * kS];
    const double* __restrict gc = &tb.g_c[n * kS];
    const double* __restrict hc = &tb.h_c[n * kS];
    for (int l = 0; l < W; ++l) pw[l] *= ar[l];  // (a/r)^(n+2)
#pragma GCC ivdep
    for (int m = 0; m < m_end; ++m) {
      for (int l = 0; l < W; ++l) Q0[m][l] = alpha[m] * out.cos_theta[l] * Q1[m][l] - beta[m] * Q2[m][l];
    }
    for (int l = 0; l < W; ++l) Q0[n][l] = tb.q_nn[n];
#pragma GCC ivdep
    for (int m = 0; m < m_end; ++m) {
      for (int l = 0; l < W; ++l) {
        const double wq = pw[l] * Q0[m][l];
        const double wq1 = pw[l] * Q1[m][l];
        Gn[m][l] += wq * gn[m];
        Hn[m][l] += wq * hn[m];
        Gt[m][l] += wq * g[m];
        Ht[m][l] += wq * h[m];
        Gc[m][l] += wq1 * gc[m];
        Hc[m][l] += wq1 * hc[m];
      }
    }
    for (int l = 0; l < W; ++l) G0[l] += pw[l] * tb.k_g0[n] * Q0[1][l];
    double (*recycled)[W] = Q2;
    Q2 = Q1;
    Q1 = Q0;
    Q0 = recycled;
  }

  // Combine the orders with C_m + i S_m = (sin θ e^{iφ})^m and D_m + i E_m = sin^(m−1) θ e^{imφ}
  // (lanes innermost, so the batch path stays vectorised here too).
  double B_r[W], B_t[W], B_p[W], C[W], S[W];
  for (int l = 0; l < W; ++l) {
    B_r[l] = Gn[0][l] + Gt[0][l];
    B_t[l] = out.sin_theta[l] * G0[l];
    B_p[l] = 0.0;
    C[l] = 1.0;
    S[l] = 0.0;
  }
  for (int m = 1; m <= N; ++m) {
    for (int l = 0; l < W; ++l) {
      const double D = out.cos_phi[l] * C[l] - out.sin_phi[l] * S[l];
      const double E = out.sin_phi[l] * C[l] + out.cos_phi[l] * S[l];
      const double c_next = C[l] * xr[l] - S[l] * yr[l];
      S[l] = S[l] * xr[l] + C[l] * yr[l];
      C[l] = c_next;
      // Σ (n+1) ρ Q g = Gn + Gt and Σ ρ R g = t Gn − Gc (likewise for h).
      const double t = out.cos_theta[l];
      B_r[l] += (Gn[m][l] + Gt[m][l]) * C[l] + (Hn[m][l] + Ht[m][l]) * S[l];
      B_t[l] -= (t * Gn[m][l] - Gc[m][l]) * D + (t * Hn[m][l] - Hc[m][l]) * E;
      B_p[l] += m * (Gt[m][l] * E - Ht[m][l] * D);
    }
  }
  for (int l = 0; l < W; ++l) {
    out.B_r[l] = B_r[l];
    out.B_theta[l] = B_t[l];
    out.B_phi[l] = B_p[l];
  }
}

// The six sums of one order m ≥ 1 over n = m..N (ColumnSweep); with kWithG0 (m = 1) also G0.
// Every sum starts from 0.0 and every product is associated as in RowSweep (0.0 + x is not folded
// to x, since it turns −0 into +0), so that the batch equals the single-point evaluation bit for bit.
template <int W, int N, bool kWithG0>
inline void OrderSums(const SphericalHarmonicField::Tables& tb, int m, const double* cos_theta,
                      const double (*pw)[W], double* Gn, double* Hn, double* Gt, double* Ht, double* Gc, double* Hc,
                      double* G0) {
  constexpr int kS = SphericalHarmonicField::kRowStride;
  double Q1[W], Q2[W];
  {
    // n = m: Q_m^m is a constant and Q_{m−1}^m = 0.
    const int k = m * kS + m;
    const double q = tb.q_nn[m];
    for (int l = 0; l < W; ++l) {
      const double wq = pw[m][l] * q;
      Gn[l] = 0.0 + wq * tb.g_n[k];
      Hn[l] = 0.0 + wq * tb.h_n[k];
      Gt[l] = 0.0 + wq * tb.g[k];
      Ht[l] = 0.0 + wq * tb.h[k];
      Gc[l] = Hc[l] = 0.0;
      if constexpr (kWithG0) G0[l] += pw[m][l] * tb.k_g0[m] * q;
      Q1[l] = q;
      Q2[l] = 0.0;
    }
  }
  for (int n = m + 1; n <= N; ++n) {
    const int k = n * kS + m;
    const double al = tb.alpha[k], be = tb.beta[k];
    const double g = tb.g[k], h = tb.h[k], gn = tb.g_n[k], hn = tb.h_n[k], gc = tb.g_c[k], hc = tb.h_c[k];
    for (int l = 0; l < W; ++l) {
      const double q = al * cos_theta[l] * Q1[l] - be * Q2[l];
      const double wq = pw[n][l] * q;
      const double wq1 = pw[n][l] * Q1[l];
      Q2[l] = Q1[l];
      Q1[l] = q;
      Gn[l] += wq * gn;
      Hn[l] += wq * hn;
      Gt[l] += wq * g;
      Ht[l] += wq * h;
      Gc[l] += wq1 * gc;
      Hc[l] += wq1 * hc;
      if constexpr (kWithG0) G0[l] += pw[n][l] * tb.k_g0[n] * q;
    }
  }
}

// Column sweep, used for batches (kBatchLanes points vectorised across lanes): the same sums as RowSweep,
// but order by order (m outer, n inner), so the six sums of an order stay in registers instead of
// being loaded and stored once per term; the recursion's dependency chain is hidden by the W lanes.
// Q_n^1 of the m = 1 column also feeds the m = 0 part of B_θ (G0), which is complete before the
// first order's B_θ term is subtracted, as in RowSweep.
template <int W, int N>
void ColumnSweep(const SphericalHarmonicField::Tables& tb, const double* x, const double* y, const double* z,
                 LaneField<W>& out) {
  constexpr int kS = SphericalHarmonicField::kRowStride;
  double xr[W], yr[W], ar[W];
  SetUpGeometry<W>(x, y, z, out, xr, yr, ar);
  double pw[N + 1][W];  // (a/r)^(n+2)
  for (int l = 0; l < W; ++l) pw[0][l] = ar[l] * ar[l];
  for (int n = 1; n <= N; ++n) {
    for (int l = 0; l < W; ++l) pw[n][l] = pw[n - 1][l] * ar[l];
  }
  double B_r[W], B_t[W], B_p[W], C[W], S[W], G0[W];
  for (int l = 0; l < W; ++l) {
    B_r[l] = B_t[l] = B_p[l] = G0[l] = S[l] = 0.0;
    C[l] = 1.0;
  }
  // m = 0: only B_r (B_φ has a factor m; B_θ comes from G0), as Σ n ρ Q g + Σ ρ Q g like RowSweep.
  {
    double Q1[W], Q2[W], Gn0[W], Gt0[W];
    for (int l = 0; l < W; ++l) {
      Q1[l] = 1.0;  // Q_0^0
      Q2[l] = Gn0[l] = Gt0[l] = 0.0;
    }
    for (int n = 1; n <= N; ++n) {
      const int k = n * kS;
      for (int l = 0; l < W; ++l) {
        const double q = tb.alpha[k] * out.cos_theta[l] * Q1[l] - tb.beta[k] * Q2[l];
        Q2[l] = Q1[l];
        Q1[l] = q;
        const double wq = pw[n][l] * q;
        Gn0[l] += wq * tb.g_n[k];
        Gt0[l] += wq * tb.g[k];
      }
    }
    for (int l = 0; l < W; ++l) B_r[l] = Gn0[l] + Gt0[l];
  }
  for (int m = 1; m <= N; ++m) {
    double D[W], E[W];
    for (int l = 0; l < W; ++l) {
      D[l] = out.cos_phi[l] * C[l] - out.sin_phi[l] * S[l];
      E[l] = out.sin_phi[l] * C[l] + out.cos_phi[l] * S[l];
      const double c_next = C[l] * xr[l] - S[l] * yr[l];
      S[l] = S[l] * xr[l] + C[l] * yr[l];
      C[l] = c_next;
    }
    double Gn[W], Hn[W], Gt[W], Ht[W], Gc[W], Hc[W];
    if (m == 1) {
      OrderSums<W, N, true>(tb, m, out.cos_theta, pw, Gn, Hn, Gt, Ht, Gc, Hc, G0);
      for (int l = 0; l < W; ++l) B_t[l] = out.sin_theta[l] * G0[l];
    } else {
      OrderSums<W, N, false>(tb, m, out.cos_theta, pw, Gn, Hn, Gt, Ht, Gc, Hc, G0);
    }
    for (int l = 0; l < W; ++l) {
      const double t = out.cos_theta[l];
      B_r[l] += (Gn[l] + Gt[l]) * C[l] + (Hn[l] + Ht[l]) * S[l];
      B_t[l] -= (t * Gn[l] - Gc[l]) * D[l] + (t * Hn[l] - Hc[l]) * E[l];
      B_p[l] += m * (Gt[l] * E[l] - Ht[l] * D[l]);
    }
  }
  for (int l = 0; l < W; ++l) {
    out.B_r[l] = B_r[l];
    out.B_theta[l] = B_t[l];
    out.B_phi[l] = B_p[l];
  }
}

template <int W>
using Kernel = void (*)(const SphericalHarmonicField::Tables&, const double*, const double*, const double*,
                        LaneField<W>&);

template <std::size_t... Degrees>
constexpr std::array<Kernel<1>, sizeof...(Degrees)> MakeRowKernels(std::index_sequence<Degrees...>) {
  return {&RowSweep<1, static_cast<int>(Degrees)>...};
}
template <int W, std::size_t... Degrees>
constexpr std::array<Kernel<W>, sizeof...(Degrees)> MakeColumnKernels(std::index_sequence<Degrees...>) {
  return {&ColumnSweep<W, static_cast<int>(Degrees)>...};
}

// Kernels for degrees 0..kMaxDegree (entry 0 is never used: the constructor requires degree ≥ 1).
Kernel<1> SinglePointKernel(int degree) {
  static constexpr auto kKernels = MakeRowKernels(std::make_index_sequence<kMaxDegree + 1>{});
  return kKernels[degree];
}
template <int W>
Kernel<W> BatchKernel(int degree) {
  static constexpr auto kKernels = MakeColumnKernels<W>(std::make_index_sequence<kMaxDegree + 1>{});
  return kKernels[degree];
}

// Spherical (r̂, θ̂, φ̂) components → ECEF.
inline void ToEcef(double B_r, double B_t, double B_p, double ct, double st, double cp, double sp, double& Bx,
                   double& By, double& Bz) {
  const double B_rho = B_r * st + B_t * ct;  // cylindrical radial component
  Bx = B_rho * cp - B_p * sp;
  By = B_rho * sp + B_p * cp;
  Bz = B_r * ct - B_t * st;
}

constexpr int kBatchLanes = 16;

// The batch loop of both FieldEcefBatch overloads: blocks of kBatchLanes points through the kernel.
// load(i, x, y, z) reads point i; store(i, Bx, By, Bz) takes its field in ECEF. A short final block
// repeats its last point so every lane holds a valid position.
template <class Load, class Store>
void RunBatch(const SphericalHarmonicField::Tables& tables, int degree, std::size_t count, Load load, Store store) {
  constexpr int W = kBatchLanes;
  const Kernel<W> kernel = BatchKernel<W>(degree);
  LaneField<W> f;
  double px[W], py[W], pz[W];
  for (std::size_t start = 0; start < count; start += W) {
    const std::size_t lanes = std::min<std::size_t>(W, count - start);
    for (int l = 0; l < W; ++l) load(start + std::min<std::size_t>(l, lanes - 1), px[l], py[l], pz[l]);
    kernel(tables, px, py, pz, f);
    for (std::size_t l = 0; l < lanes; ++l) {
      double Bx, By, Bz;
      ToEcef(f.B_r[l], f.B_theta[l], f.B_phi[l], f.cos_theta[l], f.sin_theta[l], f.cos_phi[l], f.sin_phi[l], Bx, By,
             Bz);
      store(start + l, Bx, By, Bz);
    }
  }
}

}  // namespace

SphericalHarmonicField::SphericalHarmonicField(const GaussCoefficients& coefficients, int degree)
    : degree_(degree) {
  MAGSIM_CHECK(degree >= 1 && degree <= coefficients.degree && degree <= kMaxDegree, "degree within the coefficients' and the tables' size");
  Tables& tb = tables_;
  const int size = (degree + 1) * kRowStride;
  for (auto* v : {&tb.g, &tb.h, &tb.alpha, &tb.beta, &tb.g_n, &tb.h_n, &tb.g_c, &tb.h_c}) {
    v->assign(size, 0.0);
  }
  tb.q_nn.assign(degree + 1, 1.0);
  tb.k_g0.assign(degree + 1, 0.0);
  // Q_n^n = √((2 − δ_n0)(2n)!) / (2^n n!) by Q_n^n = Q_{n−1}^{n−1} √((2n − 1)/(2n)) for n ≥ 2.
  for (int n = 2; n <= degree; ++n) tb.q_nn[n] = tb.q_nn[n - 1] * std::sqrt((2.0 * n - 1.0) / (2.0 * n));
  for (int n = 1; n <= degree; ++n) {
    const double nn = n;
    tb.k_g0[n] = std::sqrt(nn * (nn + 1.0) / 2.0) * coefficients.g(n, 0) * kTeslaPerNanotesla;
    for (int m = 0; m <= n; ++m) {
      const int k = n * kRowStride + m;
      const double mm = m;
      tb.g[k] = coefficients.g(n, m) * kTeslaPerNanotesla;
      tb.h[k] = coefficients.h(n, m) * kTeslaPerNanotesla;
      const double c = std::sqrt(nn * nn - mm * mm);
      tb.g_n[k] = nn * tb.g[k];
      tb.h_n[k] = nn * tb.h[k];
      tb.g_c[k] = c * tb.g[k];
      tb.h_c[k] = c * tb.h[k];
      if (m < n) {
        // Schmidt recursion Q_n^m = [(2n − 1) t Q_{n−1}^m − √((n − 1)² − m²) Q_{n−2}^m] / √(n² − m²)
        tb.alpha[k] = (2.0 * nn - 1.0) / c;
        tb.beta[k] = std::sqrt(std::max(0.0, (nn - 1.0) * (nn - 1.0) - mm * mm)) / c;
      }
    }
  }
}

Eigen::Vector3d SphericalHarmonicField::FieldEcef(const Eigen::Vector3d& r_E_m) const {
  LaneField<1> f;
  SinglePointKernel(degree_)(tables_, &r_E_m.x(), &r_E_m.y(), &r_E_m.z(), f);
  Eigen::Vector3d B_E;
  ToEcef(f.B_r[0], f.B_theta[0], f.B_phi[0], f.cos_theta[0], f.sin_theta[0], f.cos_phi[0], f.sin_phi[0], B_E.x(),
         B_E.y(), B_E.z());
  return B_E;
}

SphericalField SphericalHarmonicField::FieldSpherical(const Eigen::Vector3d& r_E_m) const {
  LaneField<1> f;
  SinglePointKernel(degree_)(tables_, &r_E_m.x(), &r_E_m.y(), &r_E_m.z(), f);
  return {f.B_r[0], f.B_theta[0], f.B_phi[0]};
}

void SphericalHarmonicField::FieldEcefBatch(std::size_t count, const double* x, const double* y, const double* z,
                                            double* Bx, double* By, double* Bz) const {
  RunBatch(
      tables_, degree_, count,
      [&](std::size_t i, double& px, double& py, double& pz) {
        px = x[i];
        py = y[i];
        pz = z[i];
      },
      [&](std::size_t i, double bx, double by, double bz) {
        Bx[i] = bx;
        By[i] = by;
        Bz[i] = bz;
      });
}

void SphericalHarmonicField::FieldEcefBatch(std::span<const Eigen::Vector3d> r_E_m,
                                            std::span<Eigen::Vector3d> B_E_T) const {
  MAGSIM_CHECK(r_E_m.size() == B_E_T.size(), "one output per position");
  RunBatch(
      tables_, degree_, r_E_m.size(),
      [&](std::size_t i, double& px, double& py, double& pz) {
        px = r_E_m[i].x();
        py = r_E_m[i].y();
        pz = r_E_m[i].z();
      },
      [&](std::size_t i, double bx, double by, double bz) { B_E_T[i] = Eigen::Vector3d(bx, by, bz); });
}

}  // namespace magsim
