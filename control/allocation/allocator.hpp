#pragma once
/// The allocation stage of a loop: the law's torque demand T_c (control/laws/control_law.hpp) and the
/// field the loop uses (B_used_B: its on-board model rotated with the estimated attitude, or its
/// magnetometer reading) → commanded rod dipoles and wheel torque, plus the law's direct dipole
/// (B-dot, unloading) when it has one. The method is chosen once at setup from the registry
/// (control/allocation/registry.hpp). Never throws after construction.
#include <array>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "control/allocation/allocation.hpp"
#include "control/laws/control_law.hpp"
#include "control/laws/rod_limits.hpp"
#include "core/schema.hpp"

namespace magsim {

class Allocator {
 public:
  virtual ~Allocator() = default;
  /// T_c_B_Nm: torque demand [N·m]; B_used_B_T: the loop's field in body axes [T].
  virtual AllocationResult Allocate(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_used_B_T) const = 0;
};

struct AllocationConfig;

/// One allocation method of the registry.
struct AllocationMethod {
  std::string_view name;   ///< the word of `allocation.method`
  std::string_view doc;
  bool needs_xz_rods;      ///< divides by B_y with rods on x and z (allocation.hpp)
  bool uses_wheel;         ///< commands wheel torque (perpendicular does not)
  std::unique_ptr<Allocator> (*make)(const AllocationConfig& config, const std::array<bool, 3>& rod_axes);
};

/// The registry: every allocation method, in the order the docs list them.
extern const std::array<AllocationMethod, 4> kAllocationMethods;

struct AllocationConfig {              // section `allocation`
  const AllocationMethod* method{&kAllocationMethods[0]};
  double singular_fraction{kDefaultSingularFraction};  ///< eq24: |B_y| below this fraction of |B| is near-singular [-]
  double regularization{1e-6};         ///< least_squares: λ = regularization·|B|² [-]
  bool limit_rods{false};              ///< the flight software limits the dipole before the wheel closes y [-]
  bool limit_rods_given{false};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Choice("method", method, kAllocationMethods).Doc("how T_c becomes rod dipoles and wheel torque"));
    v(Number("singular_fraction", singular_fraction).In(Range::Open(0, 1))
          .Doc("eq24: |B_y|/|B| below this counts as near-singular and B_y is clamped to it"));
    v(Number("regularization", regularization).In(Range::Open(0, 1)).Doc("least_squares: damping λ/|B|²"));
    v(Bool("limit_rods", limit_rods).Given(&limit_rods_given)
          .Doc("true: the flight software scales the dipole into the rod limits (direction kept) and the wheel closes "
               "y against the limited rods, τ_w = T_c,y − (m × B)_y; false: the hardware clips after the allocation"));
  }
};

/// The allocator of config.method (rod_axes: which body axes carry a rod).
inline std::unique_ptr<Allocator> MakeAllocator(const AllocationConfig& config, const std::array<bool, 3>& rod_axes) {
  return config.method->make(config, rod_axes);
}

/// The stage: allocates law.T_c_B_Nm and adds law.m_direct_B_Am2 when the law has a direct dipole;
/// a direct dipole with T_c = 0 (B-dot) is commanded as it is, with zero wheel torque.
AllocationResult AllocateLawOutput(const Allocator& allocator, const LawOutput& law, const Eigen::Vector3d& B_used_B_T);

/// allocation.limit_rods: the flight software limits the dipole of `inner` as the hardware will
/// (rod_limits.hpp LimitKeepingDirection: drop, then scale keeping the direction), and when the
/// method uses the wheel (wheel_closes_y) recomputes the wheel torque from the limited dipole,
/// τ_w = T_c,y − (m_lim × B)_y, the y-row of m × B + τ_w ŷ = T_c. Why: when B_y is small, Eq. 24 asks
/// for dipoles far beyond the limits together with a wheel torque that cancels their large y torque;
/// the hardware then scales the rods down, the cancellation fails and the whole excess lands on
/// pitch. Limiting first keeps the y torque exact (x and z are what the limited rods make). A law's
/// direct dipole (unloading) is added after this, as with every method, and the hardware limits the
/// sum. A wrapper around the method, so that the loop's stage is the same call with or without it.
class RodLimitingAllocator final : public Allocator {
 public:
  RodLimitingAllocator(std::unique_ptr<Allocator> inner, const RodSet& rods, bool wheel_closes_y)
      : inner_(std::move(inner)), rods_(rods), wheel_closes_y_(wheel_closes_y) {}
  AllocationResult Allocate(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& B_used_B_T) const override;

 private:
  std::unique_ptr<Allocator> inner_;
  RodSet rods_;
  bool wheel_closes_y_;
};

}  // namespace magsim
