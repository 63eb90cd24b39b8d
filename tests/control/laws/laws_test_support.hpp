#pragma once
// Shared pieces of the control/laws tests: a classic RK4 step of the rigid-body plant
// (dynamics/rigid_body.hpp) with the control evaluated at every stage (an ideal, continuous actuator,
// so that Lyapunov and frequency checks see integration error only, not sampling), an aligned-dipole
// Earth field, and a zero-crossing frequency estimate.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/constants.hpp"
#include "dynamics/rigid_body.hpp"

namespace magsim::laws_test {

/// What an actuator applies during a stage: external torque and wheel motor torque.
struct Actuation {
  Eigen::Vector3d T_ext_B_Nm{Eigen::Vector3d::Zero()};
  double tau_wheel_Nm{0.0};
};

/// One RK4 step of length dt from time t; control(t, state) is called at the four stages with the
/// state's quaternion normalised. The quaternion is renormalised after the step (as Plant::Step).
template <class Control>
RigidBodyState ContinuousStep(const RigidBodyPlant& plant, const RigidBodyState& s, double t, double dt,
                              Control&& control) {
  const auto f = [&](double tt, const RigidBodyStateVector& x) {
    RigidBodyState stage = UnpackState(x);
    stage.q_IB.normalize();
    const Actuation a = control(tt, stage);
    return plant.Derivative(x, a.T_ext_B_Nm, a.tau_wheel_Nm);
  };
  const auto axpy = [](const RigidBodyStateVector& x, double h, const RigidBodyStateVector& k) {
    RigidBodyStateVector y;
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] + h * k[i];
    return y;
  };
  const RigidBodyStateVector x0 = PackState(s);
  const RigidBodyStateVector k1 = f(t, x0);
  const RigidBodyStateVector k2 = f(t + dt / 2, axpy(x0, dt / 2, k1));
  const RigidBodyStateVector k3 = f(t + dt / 2, axpy(x0, dt / 2, k2));
  const RigidBodyStateVector k4 = f(t + dt, axpy(x0, dt, k3));
  RigidBodyStateVector x1;
  for (std::size_t i = 0; i < x0.size(); ++i) x1[i] = x0[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  RigidBodyState out = UnpackState(x1);
  out.q_IB.normalize();
  return out;
}

/// Field of a dipole at the Earth's centre pointing along −z_I (the Earth's dipole, north magnetic
/// pole in the south): B = B0 (a/r)³ (ẑ − 3 (ẑ·r̂) r̂), B0 = 3e-5 T at the reference radius a [T].
/// A test input, not a truth: the laws only need a field that turns along the orbit.
inline Eigen::Vector3d AlignedDipole_I_T(const Eigen::Vector3d& r_I_m) {
  constexpr double kB0_T = 3.0e-5;
  const double r = r_I_m.norm();
  const Eigen::Vector3d r_hat = r_I_m / r;
  const double scale = kB0_T * std::pow(kGeomagneticReferenceRadius_m / r, 3);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  return scale * (z - 3.0 * z.dot(r_hat) * r_hat);
}

/// Mean frequency [rad/s] of a sampled signal from its upward and downward zero crossings (linear
/// interpolation between samples), over the span from the first to the last crossing. Needs at
/// least three crossings; returns NaN otherwise.
inline double ZeroCrossingFrequency_rad_s(const std::vector<double>& t_s, const std::vector<double>& y) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if ((y[i - 1] < 0.0) != (y[i] < 0.0)) {
      const double f = y[i - 1] / (y[i - 1] - y[i]);
      crossings.push_back(t_s[i - 1] + f * (t_s[i] - t_s[i - 1]));
    }
  }
  if (crossings.size() < 3) return std::nan("");
  const double half_periods = static_cast<double>(crossings.size() - 1);
  return kPi * half_periods / (crossings.back() - crossings.front());
}

/// Least-squares slope of log(y) against t: the decay rate −slope [1/s] of an exponential envelope.
inline double LogDecayRate_1_s(const std::vector<double>& t_s, const std::vector<double>& y) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  const double n = static_cast<double>(t_s.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    const double ly = std::log(y[i]);
    st += t_s[i];
    sy += ly;
    stt += t_s[i] * t_s[i];
    sty += t_s[i] * ly;
  }
  return -(n * sty - st * sy) / (n * stt - st * st);
}

}  // namespace magsim::laws_test
