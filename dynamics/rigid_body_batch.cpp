#include "rigid_body_batch.hpp"

#include <algorithm>
#include <string>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "core/input_error.hpp"

namespace magsim {

// The same stepper as RigidBodyPlant::Step (classic RK4, default operations) on an Eigen vector:
// odeint's vector-space algebra evaluates t = a1·x + a2·k (and the five-term sum) element by element
// in the same order as the array algebra, in SIMD pairs, so the bits are the same.
struct RigidBodyBatch::Stepper {
  // always_resizer: the stepper's temporaries follow the number of bodies (a size check per step).
  boost::numeric::odeint::runge_kutta4_classic<Eigen::VectorXd, double, Eigen::VectorXd, double,
                                               boost::numeric::odeint::vector_space_algebra,
                                               boost::numeric::odeint::default_operations,
                                               boost::numeric::odeint::always_resizer>
      rk4;
};

RigidBodyBatch::RigidBodyBatch(const RigidBodyPlant& plant) : plant_(plant), stepper_(std::make_unique<Stepper>()) {}

RigidBodyBatch::~RigidBodyBatch() = default;

void RigidBodyBatch::Resize(std::size_t bodies) {
  if (bodies == size()) return;
  x_.conservativeResize(static_cast<Eigen::Index>(8 * bodies));
  torques_B_Nm_.resize(bodies);
  wheel_torques_Nm_.resize(bodies);
}

void RigidBodyBatch::Set(std::size_t i, const RigidBodyState& s, const Eigen::Vector3d& T_ext_B_Nm, double tau_wheel_Nm) {
  const RigidBodyStateVector x = PackState(s);
  std::copy(x.begin(), x.end(), x_.data() + 8 * i);
  torques_B_Nm_[i] = T_ext_B_Nm;
  wheel_torques_Nm_[i] = tau_wheel_Nm;
}

void RigidBodyBatch::Step(double dt_s) {
  if (!(dt_s > 0.0)) throw InputError("RigidBodyBatch::Step: dt_s = " + std::to_string(dt_s) + ": must be > 0");
  const auto system = [this](const Eigen::VectorXd& x, Eigen::VectorXd& dxdt, double /*t*/) {
    for (std::size_t i = 0; i < wheel_torques_Nm_.size(); ++i) {
      plant_.DerivativeInto(x.data() + 8 * i, torques_B_Nm_[i], wheel_torques_Nm_[i], dxdt.data() + 8 * i);
    }
  };
  stepper_->rk4.do_step(system, x_, 0.0, dt_s);  // autonomous system: the start time is irrelevant
}

RigidBodyState RigidBodyBatch::Get(std::size_t i) const {
  RigidBodyStateVector x;
  std::copy_n(x_.data() + 8 * i, x.size(), x.begin());
  RigidBodyState s = UnpackState(x);
  s.q_IB.normalize();  // as RigidBodyPlant::Step
  return s;
}

}  // namespace magsim
