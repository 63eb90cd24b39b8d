// The allocation registry: one line per method (control/allocation/allocator.hpp). A new method is
// its source pair, its test and one line here; `allocation.method` and docs/configuration.md list
// it from this table.
#include "control/allocation/allocator.hpp"

namespace magsim {
namespace {

// One allocator per method: a closure over the method's parameter, called through the interface.
template <class Fn>
class MethodAllocator final : public Allocator {
 public:
  explicit MethodAllocator(Fn allocate) : allocate_(allocate) {}
  AllocationResult Allocate(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B) const override {
    return allocate_(T_c, B);
  }

 private:
  Fn allocate_;
};

template <class F>
std::unique_ptr<Allocator> Make(F f) {
  return std::make_unique<MethodAllocator<F>>(f);
}

using V = const Eigen::Vector3d&;

std::unique_ptr<Allocator> MakeEq24(const AllocationConfig& c, const std::array<bool, 3>&) {
  const double fraction = c.singular_fraction;
  return Make([fraction](V T, V B) { return AllocateEq24(T, B, fraction); });
}
std::unique_ptr<Allocator> MakeLeastSquares(const AllocationConfig& c, const std::array<bool, 3>&) {
  const double regularization = c.regularization;
  return Make([regularization](V T, V B) { return AllocateLeastSquares(T, B, regularization); });
}
std::unique_ptr<Allocator> MakeCrossProduct(const AllocationConfig&, const std::array<bool, 3>& rod_axes) {
  return Make([rod_axes](V T, V B) { return AllocateCrossProduct(T, B, rod_axes); });
}

std::unique_ptr<Allocator> MakePerpendicular(const AllocationConfig&, const std::array<bool, 3>& rod_axes) {
  return Make([rod_axes](V T, V B) { return AllocatePerpendicular(T, B, rod_axes); });
}

}  // namespace

const std::array<AllocationMethod, 4> kAllocationMethods{{
    {"eq24", "paper Eq. 24: rods on x and z, the wheel closes y (divides by B_y)", true, true, &MakeEq24},
    {"least_squares", "damped least squares of [B×] with the wheel, robust as B_y → 0", true, true, &MakeLeastSquares},
    {"cross_product", "m = B × T_c / |B|² on any rods; the wheel takes T_c,y", false, true, &MakeCrossProduct},
    {"perpendicular", "m = B × T_c / |B|² on any rods, no wheel torque: only T_c's part ⊥ B is made", false, false,
     &MakePerpendicular},
}};

}  // namespace magsim
