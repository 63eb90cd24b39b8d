#pragma once
/// K independent bodies of one RigidBodyPlant advanced together by one RK4 step: the closed loop's K
/// loops, which share the plant but not their states. Each body gets exactly the arithmetic that
/// RigidBodyPlant::Step gives it alone (the same right-hand side, the same classic RK4 coefficients
/// and order of operations, the same renormalisation), so the results are bit-identical (tested).
/// Why: the right-hand side is a chain of dependent products; with all bodies in one state vector
/// the CPU overlaps the K independent chains instead of waiting on each in turn (measured: the
/// paper maneuver's three loops 3 % faster although more instructions run).
/// Usage per step: Resize(K) (keeps the bodies set so far), Set() bodies 0 … K−1, Step(dt), Get(i).
/// No heap allocation per step while K stays the same. Throws InputError unless dt_s > 0.
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dynamics/rigid_body.hpp"

namespace magsim {

class RigidBodyBatch {
 public:
  explicit RigidBodyBatch(const RigidBodyPlant& plant);
  ~RigidBodyBatch();
  RigidBodyBatch(const RigidBodyBatch&) = delete;
  RigidBodyBatch& operator=(const RigidBodyBatch&) = delete;

  void Resize(std::size_t bodies);
  std::size_t size() const { return wheel_torques_Nm_.size(); }
  /// Body i < size() with T_ext_B_Nm and tau_wheel_Nm as for RigidBodyPlant::Step, held over the step.
  void Set(std::size_t i, const RigidBodyState& state, const Eigen::Vector3d& T_ext_B_Nm, double tau_wheel_Nm);
  void Step(double dt_s);
  /// Body i after Step (quaternion renormalised, as RigidBodyPlant::Step).
  RigidBodyState Get(std::size_t i) const;

 private:
  struct Stepper;
  const RigidBodyPlant& plant_;
  std::unique_ptr<Stepper> stepper_;
  Eigen::VectorXd x_;                              ///< 8 doubles per body, RigidBodyStateVector layout
  std::vector<Eigen::Vector3d> torques_B_Nm_;      ///< T_ext_B per body [N·m]
  std::vector<double> wheel_torques_Nm_;           ///< τ_w per body [N·m]
};

}  // namespace magsim
