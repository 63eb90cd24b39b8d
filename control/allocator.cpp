#include "allocator.hpp"

#include <stdexcept>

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

}  // namespace

std::unique_ptr<Allocator> MakeAllocatorFromConfig(const AllocationConfig& c, const std::array<bool, 3>& rod_axes) {
  using V = const Eigen::Vector3d&;
  const double fraction = c.singular_fraction, regularization = c.regularization;
  if (c.method == "eq24") return Make([fraction](V T, V B) { return AllocateEq24(T, B, fraction); });
  if (c.method == "least_squares") {
    return Make([regularization](V T, V B) { return AllocateLeastSquares(T, B, regularization); });
  }
  if (c.method == "cross_product") return Make([rod_axes](V T, V B) { return AllocateCrossProduct(T, B, rod_axes); });
  throw std::invalid_argument("allocation.method = " + c.method + ": unknown");
}

AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T) {
  AllocationResult a = allocator.Allocate(law.T_c_B_Nm, B_used_B_T);
  if (law.has_direct_dipole) a.m_B_Am2 += law.m_direct_B_Am2;
  return a;
}

}  // namespace magsim
