#include "spherical_harmonic.hpp"
#include "core/check.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>

#include "core/constants.hpp"
#include "fieldmodels/column_sweep.hpp"

namespace magsim {
namespace field_kernel {
namespace {
#include "fieldmodels/lane_geometry.inc"
}  // namespace

bool CpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
}  // namespace field_kernel

namespace {

using field_kernel::LaneField;
using field_kernel::SetUpGeometry;

// The sums both sweeps compute and the field they give: fieldmodels/column_sweep.inc.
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

template <int W>
using Kernel = void (*)(const SphericalHarmonicField::Tables&, const double*, const double*, const double*,
                        LaneField<W>&);

template <std::size_t... Degrees>
constexpr std::array<Kernel<1>, sizeof...(Degrees)> MakeRowKernels(std::index_sequence<Degrees...>) {
  return {&RowSweep<1, static_cast<int>(Degrees)>...};
}
// Kernels for degrees 0..kMaxDegree (entry 0 is never used: the constructor requires degree ≥ 1).
Kernel<1> SinglePointKernel(int degree) {
  static constexpr auto kKernels = MakeRowKernels(std::make_index_sequence<kMaxDegree + 1>{});
  return kKernels[degree];
}
// The batch kernel for this CPU (fieldmodels/column_sweep.hpp: both give the same bits).
field_kernel::BatchKernel ChosenBatchKernel(int degree) {
  return field_kernel::CpuHasAvx2() ? field_kernel::Avx2BatchKernel(degree) : field_kernel::BaselineBatchKernel(degree);
}

// Spherical (r̂, θ̂, φ̂) components → ECEF.
inline void ToEcef(double B_r, double B_t, double B_p, double ct, double st, double cp, double sp, double& Bx,
                   double& By, double& Bz) {
  const double B_rho = B_r * st + B_t * ct;  // cylindrical radial component
  Bx = B_rho * cp - B_p * sp;
  By = B_rho * sp + B_p * cp;
  Bz = B_r * ct - B_t * st;
}

// The batch loop of both FieldEcefBatch overloads: blocks of kBatchLanes points through the kernel.
// load(i, x, y, z) reads point i; store(i, Bx, By, Bz) takes its field in ECEF. A short final block
// repeats its last point so every lane holds a valid position.
template <class Load, class Store>
void RunBatch(const field_kernel::KernelTables& kernel_tables, int degree, std::size_t count, Load load, Store store) {
  constexpr int W = field_kernel::kBatchLanes;
  const field_kernel::BatchKernel kernel = ChosenBatchKernel(degree);
  LaneField<W> f;
  double px[W], py[W], pz[W];
  for (std::size_t start = 0; start < count; start += W) {
    const std::size_t lanes = std::min<std::size_t>(W, count - start);
    for (int l = 0; l < W; ++l) load(start + std::min<std::size_t>(l, lanes - 1), px[l], py[l], pz[l]);
    kernel(kernel_tables, px, py, pz, f);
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

field_kernel::KernelTables SphericalHarmonicField::kernel_tables() const {
  const Tables& t = tables_;
  return {t.g.data(), t.h.data(), t.alpha.data(), t.beta.data(), t.g_n.data(), t.h_n.data(),
          t.g_c.data(), t.h_c.data(), t.q_nn.data(), t.k_g0.data()};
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
      kernel_tables(), degree_, count,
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
      kernel_tables(), degree_, r_E_m.size(),
      [&](std::size_t i, double& px, double& py, double& pz) {
        px = r_E_m[i].x();
        py = r_E_m[i].y();
        pz = r_E_m[i].z();
      },
      [&](std::size_t i, double bx, double by, double bz) { B_E_T[i] = Eigen::Vector3d(bx, by, bz); });
}

}  // namespace magsim
