#pragma once
/// The batch kernel of SphericalHarmonicField: the column sweep over kBatchLanes points
/// (fieldmodels/column_sweep.inc), compiled twice, for baseline x86-64 (SSE2: two lanes per instruction,
/// column_sweep_baseline.cpp) and for AVX2 (four, column_sweep_avx2.cpp). spherical_harmonic.cpp picks
/// one by the CPU when it first evaluates a batch. The AVX2 unit is compiled without FMA and with
/// -ffp-contract=off, so every lane performs the same roundings in the same order in both: the same
/// bits (tests/fieldmodels/physics_test.cpp compares the two kernels, and the batch with the
/// single-point evaluation). Internal to fieldmodels/.
#include "core/constants.hpp"

namespace magsim::field_kernel {

/// Row stride of the coefficient tables: kMaxDegree + 1 orders rounded up to even (zero padding).
inline constexpr int kRowStride = (kMaxDegree + 2) & ~1;
/// Points per kernel call.
inline constexpr int kBatchLanes = 16;

/// SphericalHarmonicField::Tables as plain pointers (entry n·kRowStride + m; q_nn and k_g0 per n).
/// Plain pointers, so that the AVX2 unit instantiates no library template: an out-of-line copy of
/// one, compiled for AVX2, could be the copy the linker keeps for every other caller.
struct KernelTables {
  const double *g, *h, *alpha, *beta, *g_n, *h_n, *g_c, *h_c, *q_nn, *k_g0;
};

/// Output of the kernel for W lanes: spherical components plus the geometry needed to rotate them.
template <int W>
struct LaneField {
  double B_r[W], B_theta[W], B_phi[W];
  double cos_theta[W], sin_theta[W], cos_phi[W], sin_phi[W];
};

using BatchKernel = void (*)(const KernelTables& tables, const double* x_m, const double* y_m, const double* z_m,
                             LaneField<kBatchLanes>& out);

/// The kernel of `degree` (1 … kMaxDegree) for any x86-64 CPU.
BatchKernel BaselineBatchKernel(int degree);
/// The same for AVX2; call it only where CpuHasAvx2().
BatchKernel Avx2BatchKernel(int degree);
/// The running CPU has AVX2.
bool CpuHasAvx2();

}  // namespace magsim::field_kernel
