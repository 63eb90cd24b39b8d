#include "bdot.hpp"

namespace magsim {
namespace {

double Sign(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0; }

}  // namespace

BdotOutput BdotCommand(const BdotParameters& p, const Eigen::Vector3d& b, const BdotState& state, const RodSet& rods) {
  BdotOutput out{Eigen::Vector3d::Zero(), BdotState{b, true}};
  if (!state.has_previous) return out;
  const Eigen::Vector3d& b_prev = state.previous_b_B_T;
  switch (p.variant) {
    case BdotVariant::kClassic:
      out.m_B_Am2 = LimitKeepingDirection(-p.gain * (b - b_prev) / p.sample_period_s, rods);
      break;
    case BdotVariant::kNormalized: {
      const double b_norm = b.norm(), b_prev_norm = b_prev.norm();
      if (b_norm > 0.0 && b_prev_norm > 0.0) {
        const Eigen::Vector3d du = b / b_norm - b_prev / b_prev_norm;
        out.m_B_Am2 = LimitKeepingDirection(-(p.gain / b_norm) * du / p.sample_period_s, rods);
      }
      break;
    }
    case BdotVariant::kBangBang:
      for (int i = 0; i < 3; ++i) {
        const double s = Sign(b[i] - b_prev[i]);
        if (rods.present[i] && s != 0.0) out.m_B_Am2[i] = -rods.max_dipole_Am2[i] * s;  // no inf·0
      }
      break;
  }
  return out;
}

}  // namespace magsim
