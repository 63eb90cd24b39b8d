// The batch kernel for AVX2: compiled with -mavx2 -ffp-contract=off (fieldmodels/CMakeLists.txt), no FMA (fieldmodels/column_sweep.hpp).
#include "fieldmodels/column_sweep.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

namespace magsim::field_kernel {
namespace {
#include "fieldmodels/lane_geometry.inc"
#include "fieldmodels/column_sweep.inc"
}  // namespace

BatchKernel Avx2BatchKernel(int degree) { return kColumnKernels.kernels[degree]; }

}  // namespace magsim::field_kernel
