#pragma once
// Test support: a loop-log row (sim/engine/log_layout.hpp, SI values in the slots of LoopColumns)
// decoded into named members, so that tests read `s.attitude_rad[0]` instead of slot arithmetic.
// Decoding is the inverse of Loop::Record; tests/sim/loop_log_test.cpp pins that round trip.
#include <array>
#include <cstddef>
#include <functional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/quaternion.hpp"

#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/engine/loop.hpp"

namespace magsim_test {

struct LoopSample {
  double time_s{0.0};
  std::array<double, 3> attitude_rad{};
  Eigen::Vector3d w_BI_B_rad_s, T_commanded_B_Nm, T_applied_B_Nm, m_B_Am2;  ///< m: y is 0 without sensor columns
  double tau_wheel_Nm{0.0}, wheel_momentum_Nms{0.0};
  Eigen::Vector3d B_model_B_T, B_true_B_T;
  Eigen::Vector3d b_meas_B_T{Eigen::Vector3d::Zero()}, attitude_est_rad{Eigen::Vector3d::Zero()};  ///< sensor columns
  double rod_on_fraction{0.0}, m_y_B_Am2{0.0};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d w_BO_B_rad_s{Eigen::Vector3d::Zero()};
  std::size_t mode{0};
};

inline LoopSample DecodeRow(const magsim::LoopColumns& c, magsim::LogRow r) {
  const auto v3 = [&](std::size_t slot) { return Eigen::Vector3d(r[slot], r[slot + 1], r[slot + 2]); };
  LoopSample s;
  s.time_s = r[c.time];
  s.attitude_rad = {r[c.attitude], r[c.attitude + 1], r[c.attitude + 2]};
  s.w_BI_B_rad_s = v3(c.rate);
  s.T_commanded_B_Nm = v3(c.T_c);
  s.T_applied_B_Nm = v3(c.T_applied);
  s.tau_wheel_Nm = r[c.tau_wheel];          // nan without a wheel
  s.wheel_momentum_Nms = r[c.h_wheel];
  s.B_model_B_T = v3(c.B_used);
  s.B_true_B_T = v3(c.B_true);
  if (c.sensors) {
    s.m_y_B_Am2 = r[c.m_y];
    s.b_meas_B_T = v3(c.b_meas);
    s.attitude_est_rad = v3(c.attitude_est);
    s.rod_on_fraction = r[c.rods_on];
  }
  s.m_B_Am2 = Eigen::Vector3d(r[c.m_x], s.m_y_B_Am2, r[c.m_z]);
  s.q_IB = magsim::FromScalarFirst({r[c.q_IB], r[c.q_IB + 1], r[c.q_IB + 2], r[c.q_IB + 3]});
  s.w_BO_B_rad_s = v3(c.w_BO);
  if (c.mode) s.mode = static_cast<std::size_t>(r[c.mode_index]);
  return s;
}

/// A SampleSink for `config` that hands each row to `f` decoded.
inline magsim::SampleSink Decoding(const magsim::ScenarioConfig& config,
                                   std::function<void(std::size_t, const LoopSample&)> f) {
  const magsim::LoopColumns columns = magsim::LoopLogColumns(config);
  return [columns, f](std::size_t i, magsim::LogRow row) { f(i, DecodeRow(columns, row)); };
}

}  // namespace magsim_test
