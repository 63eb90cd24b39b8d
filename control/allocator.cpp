#include "allocator.hpp"

#include <stdexcept>

namespace magsim {
namespace {

class Eq24Allocator final : public Allocator {
 public:
  explicit Eq24Allocator(double singular_fraction) : singular_fraction_(singular_fraction) {}
  AllocationResult Allocate(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B) const override {
    return AllocateEq24(T_c, B, singular_fraction_);
  }

 private:
  double singular_fraction_;
};

class LeastSquaresAllocator final : public Allocator {
 public:
  explicit LeastSquaresAllocator(double regularization) : regularization_(regularization) {}
  AllocationResult Allocate(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B) const override {
    return AllocateLeastSquares(T_c, B, regularization_);
  }

 private:
  double regularization_;
};

class CrossProductAllocator final : public Allocator {
 public:
  explicit CrossProductAllocator(const std::array<bool, 3>& rod_axes) : rod_axes_(rod_axes) {}
  AllocationResult Allocate(const Eigen::Vector3d& T_c, const Eigen::Vector3d& B) const override {
    return AllocateCrossProduct(T_c, B, rod_axes_);
  }

 private:
  std::array<bool, 3> rod_axes_;
};

}  // namespace

std::unique_ptr<Allocator> MakeAllocatorFromConfig(const AllocationConfig& c, const std::array<bool, 3>& rod_axes) {
  if (c.method == "eq24") return std::make_unique<Eq24Allocator>(c.singular_fraction);
  if (c.method == "least_squares") return std::make_unique<LeastSquaresAllocator>(c.regularization);
  if (c.method == "cross_product") return std::make_unique<CrossProductAllocator>(rod_axes);
  throw std::invalid_argument("allocation.method = " + c.method + ": unknown");
}

AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T) {
  // A law that only commands a dipole (B-dot: no torque demand) needs no allocation: no dipole of its
  // own, no wheel torque (the wheel holds its speed), nothing near-singular.
  if (law.has_direct_dipole && law.T_c_B_Nm.isZero(0.0)) return {law.m_direct_B_Am2, 0.0, false};
  AllocationResult a = allocator.Allocate(law.T_c_B_Nm, B_used_B_T);
  if (law.has_direct_dipole) a.m_B_Am2 += law.m_direct_B_Am2;
  return a;
}

}  // namespace magsim
