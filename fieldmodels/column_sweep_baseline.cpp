// The batch kernel for any x86-64 CPU (the project's default flags) (fieldmodels/column_sweep.hpp).
#include "fieldmodels/column_sweep.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

namespace magsim::field_kernel {
namespace {
#include "fieldmodels/lane_geometry.inc"
#include "fieldmodels/column_sweep.inc"
}  // namespace

BatchKernel BaselineBatchKernel(int degree) { return kColumnKernels.kernels[degree]; }

}  // namespace magsim::field_kernel
