#include "pd_controller.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"

namespace magsim {
namespace {

void CheckGains(const PdGains& g, const char* axis) {
  const auto fail = [&](const char* name, double value, const char* rule) {
    throw InputError(std::string("controller.") + axis + "." + name + " = " + std::to_string(value) + ": " + rule);
  };
  if (!(g.P >= 0.0) || !std::isfinite(g.P)) fail("P", g.P, "must be ≥ 0 and finite");
  if (!(g.D_s >= 0.0) || !std::isfinite(g.D_s)) fail("D", g.D_s, "must be ≥ 0 and finite");
  if (!(g.N_rad_s > 0.0) || !std::isfinite(g.N_rad_s)) fail("N", g.N_rad_s, "must be > 0 and finite");
}

}  // namespace

DiscretePdController::DiscretePdController(const std::array<PdGains, 3>& gains_xyz, double sample_period_s) {
  if (!(sample_period_s > 0.0) || !std::isfinite(sample_period_s)) {
    throw InputError("controller sample_period_s = " + std::to_string(sample_period_s) + ": must be > 0 and finite");
  }
  const char* const axis_names[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const PdGains& g = gains_xyz[static_cast<std::size_t>(i)];
    CheckGains(g, axis_names[i]);
    P_Nm_rad_[i] = g.P;
    PDN_Nm_rad_[i] = g.P * g.D_s * g.N_rad_s;
    // −expm1 keeps full precision when N Ts ≪ 1 (1 − exp would cancel).
    filter_fraction_[i] = -std::expm1(-g.N_rad_s * sample_period_s);
  }
}

Eigen::Vector3d DiscretePdController::Output(const Eigen::Vector3d& error_rad, const PdState& state) const {
  return P_Nm_rad_.cwiseProduct(error_rad) + PDN_Nm_rad_.cwiseProduct(error_rad - state.filter_rad);
}

PdState DiscretePdController::Update(const Eigen::Vector3d& error_rad, const PdState& state) const {
  PdState next;
  next.filter_rad = state.filter_rad + filter_fraction_.cwiseProduct(error_rad - state.filter_rad);
  return next;
}

}  // namespace magsim
