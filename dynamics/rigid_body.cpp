#include "rigid_body.hpp"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>  // determinant()
#include <boost/numeric/odeint.hpp>

#include "core/input_error.hpp"
#include "core/quaternion.hpp"

namespace magsim {
namespace {

// Asymmetry allowed in a user inertia: a matrix typed with ~15 significant digits is symmetric to
// ~1e-15 relative; 1e-12 accepts that and rejects any real transcription error.
constexpr double kInertiaSymmetryTolerance = 1e-12;

// std::array with odeint's default array algebra: the stepper's temporaries live on the stack. The
// classic form has the coefficients dt/2, dt/6, dt/3; for steps such as 0.1, 0.25, 0.5 or 1 s they
// equal the generic form's (1/6)·dt bit for bit, so outputs did not change when it replaced it.
using Stepper = boost::numeric::odeint::runge_kutta4_classic<RigidBodyStateVector>;

}  // namespace

RigidBodyStateVector PackState(const RigidBodyState& s) {
  const QuaternionWxyz q = ToScalarFirst(s.q_IB);
  return {q[0], q[1], q[2], q[3], s.w_BI_B_rad_s.x(), s.w_BI_B_rad_s.y(), s.w_BI_B_rad_s.z(), s.wheel_momentum_Nms};
}

RigidBodyState UnpackState(const RigidBodyStateVector& x) {
  RigidBodyState s;
  s.q_IB = FromScalarFirst({x[0], x[1], x[2], x[3]});
  s.w_BI_B_rad_s = Eigen::Vector3d(x[4], x[5], x[6]);
  s.wheel_momentum_Nms = x[7];
  return s;
}

RigidBodyPlant::RigidBodyPlant(const Eigen::Matrix3d& inertia_kgm2) : inertia_kgm2_(inertia_kgm2) {
  if (!inertia_kgm2.allFinite()) throw InputError("inertia_kgm2: all elements must be finite");
  const double asymmetry = (inertia_kgm2 - inertia_kgm2.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > kInertiaSymmetryTolerance * inertia_kgm2.cwiseAbs().maxCoeff()) {
    throw InputError("inertia_kgm2: must be symmetric (max |I − Iᵀ| = " + std::to_string(asymmetry) + " kg·m²)");
  }
  // LLT succeeds exactly for symmetric positive-definite matrices.
  const Eigen::LLT<Eigen::Matrix3d> llt(inertia_kgm2);
  if (llt.info() != Eigen::Success || !(inertia_kgm2.determinant() > 0.0)) {
    throw InputError("inertia_kgm2: must be positive definite");
  }
  inverse_inertia_1_kgm2_ = llt.solve(Eigen::Matrix3d::Identity());
  const auto off_diagonal_zero = [](const Eigen::Matrix3d& m) {
    return m(0, 1) == 0.0 && m(0, 2) == 0.0 && m(1, 0) == 0.0 && m(1, 2) == 0.0 && m(2, 0) == 0.0 && m(2, 1) == 0.0;
  };
  principal_axes_ = off_diagonal_zero(inertia_kgm2) && off_diagonal_zero(inverse_inertia_1_kgm2_);
}

RigidBodyStateVector RigidBodyPlant::Derivative(const RigidBodyStateVector& x, const Eigen::Vector3d& T_ext_B_Nm,
                                                double tau_wheel_Nm) const {
  RigidBodyStateVector dxdt;
  DerivativeInto(x.data(), T_ext_B_Nm, tau_wheel_Nm, dxdt.data());
  return dxdt;
}

void RigidBodyPlant::DerivativeInto(const double* x, const Eigen::Vector3d& T_ext_B_Nm, double tau_wheel_Nm,
                                    double* dxdt) const {
  const Eigen::Vector3d w_BI_B(x[4], x[5], x[6]);
  const double h_w = x[7];
  // The hot path of every run (4 calls per step per loop): in principal axes the two 3×3 products
  // reduce to their diagonals.
  const Eigen::Vector3d H_B = principal_axes_
                                  ? Eigen::Vector3d(inertia_kgm2_.diagonal().cwiseProduct(w_BI_B) + Eigen::Vector3d(0.0, h_w, 0.0))
                                  : Eigen::Vector3d(inertia_kgm2_ * w_BI_B + Eigen::Vector3d(0.0, h_w, 0.0));
  const Eigen::Vector3d net_B_Nm = T_ext_B_Nm + Eigen::Vector3d(0.0, tau_wheel_Nm, 0.0) - w_BI_B.cross(H_B);
  const Eigen::Vector3d w_dot = principal_axes_ ? Eigen::Vector3d(inverse_inertia_1_kgm2_.diagonal().cwiseProduct(net_B_Nm))
                                                : Eigen::Vector3d(inverse_inertia_1_kgm2_ * net_B_Nm);
  const QuaternionWxyz q_dot = QuaternionDerivative_IB({x[0], x[1], x[2], x[3]}, w_BI_B);
  dxdt[0] = q_dot[0];
  dxdt[1] = q_dot[1];
  dxdt[2] = q_dot[2];
  dxdt[3] = q_dot[3];
  dxdt[4] = w_dot.x();
  dxdt[5] = w_dot.y();
  dxdt[6] = w_dot.z();
  dxdt[7] = -tau_wheel_Nm;
}

RigidBodyState RigidBodyPlant::Step(const RigidBodyState& state, const Eigen::Vector3d& T_ext_B_Nm,
                                    double tau_wheel_Nm, double dt_s) const {
  if (!(dt_s > 0.0)) throw InputError("RigidBodyPlant::Step: dt_s = " + std::to_string(dt_s) + ": must be > 0");
  RigidBodyStateVector x = PackState(state);
  const auto system = [&](const RigidBodyStateVector& xx, RigidBodyStateVector& dxdt, double /*t*/) {
    dxdt = Derivative(xx, T_ext_B_Nm, tau_wheel_Nm);
  };
  Stepper stepper;
  stepper.do_step(system, x, 0.0, dt_s);  // autonomous system: the start time is irrelevant
  RigidBodyState next = UnpackState(x);
  next.q_IB.normalize();  // RK4 does not preserve |q| = 1; the drift per step is O(dt⁵) but accumulates
  return next;
}

double RigidBodyPlant::KineticEnergy_J(const RigidBodyState& s) const {
  return 0.5 * s.w_BI_B_rad_s.dot(inertia_kgm2_ * s.w_BI_B_rad_s);
}

Eigen::Vector3d RigidBodyPlant::AngularMomentum_I_Nms(const RigidBodyState& s) const {
  const Eigen::Vector3d H_B = inertia_kgm2_ * s.w_BI_B_rad_s + Eigen::Vector3d(0.0, s.wheel_momentum_Nms, 0.0);
  return s.q_IB * H_B;
}

}  // namespace magsim
