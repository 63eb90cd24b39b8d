// The body of the batch kernel (fieldmodels/column_sweep.hpp), included inside an anonymous namespace
// of magsim::field_kernel by column_sweep_baseline.cpp and column_sweep_avx2.cpp, after
// fieldmodels/lane_geometry.inc, so that each has its own internal copy compiled for its instruction
// set. Needs <cmath>, <cstddef> and <utility> included before.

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

// The six sums of one order m ≥ 1 over n = m..N (ColumnSweep); with kWithG0 (m = 1) also G0.
// Every sum starts from 0.0 and every product is associated as in RowSweep (0.0 + x is not folded
// to x, since it turns −0 into +0), so that the batch equals the single-point evaluation bit for bit.
template <int W, int N, bool kWithG0>
inline void OrderSums(const KernelTables& tb, int m, const double* cos_theta,
                      const double (*pw)[W], double* Gn, double* Hn, double* Gt, double* Ht, double* Gc, double* Hc,
                      double* G0) {
  constexpr int kS = kRowStride;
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
void ColumnSweep(const KernelTables& tb, const double* x, const double* y, const double* z,
                 LaneField<W>& out) {
  constexpr int kS = kRowStride;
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

struct KernelList {
  BatchKernel kernels[kMaxDegree + 1];  // entry 0 is never used: the constructor requires degree ≥ 1
};

template <std::size_t... Degrees>
constexpr KernelList MakeColumnKernels(std::index_sequence<Degrees...>) {
  return {{&ColumnSweep<kBatchLanes, static_cast<int>(Degrees)>...}};
}

constexpr KernelList kColumnKernels = MakeColumnKernels(std::make_index_sequence<kMaxDegree + 1>{});
