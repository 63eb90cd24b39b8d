#include "mode_sequencer.hpp"

#include <cmath>
#include <string>

#include "control/laws/acquisition_exit.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

// x / period as an exact integer count, or −1 when x is not a whole multiple (relative 1e-9, the
// same rule as the scenario's other multiples of the step).
long long WholeMultiple(double x, double period) {
  const double n = std::round(x / period);
  return std::fabs(n * period - x) <= 1e-9 * std::max(1.0, std::fabs(x)) ? static_cast<long long>(n) : -1;
}

}  // namespace

ModeSequencer::ModeSequencer(std::vector<ModeSpec> modes, double sample_period_s, double bias_momentum_Nms)
    : modes_(std::move(modes)), period_s_(sample_period_s), bias_momentum_Nms_(bias_momentum_Nms) {
  if (modes_.empty()) throw InputError("modes: needs at least one mode");
  if (!(period_s_ > 0.0)) throw InputError("modes: the control period must be > 0");
  for (const ModeSpec& m : modes_) {
    Ticks t;
    if (m.exit) {
      if (m.exit->wheel_at_bias && !(bias_momentum_Nms_ < 0.0)) {
        throw InputError("modes." + ClipForMessage(m.name) + ".exit.wheel_at_bias: needs spin_up.bias_momentum_Nms < 0");
      }
      t.hold = WholeMultiple(m.exit->hold_s(), period_s_);
      if (t.hold < 0) {
        throw InputError("modes." + ClipForMessage(m.name) + ".exit." + m.exit->hold_key() +
                         ": must be a whole multiple of the control period");
      }
    }
    if (std::isfinite(m.max_duration_s)) {
      t.max = WholeMultiple(m.max_duration_s, period_s_);
      if (t.max <= 0) {
        throw InputError("modes." + ClipForMessage(m.name) + ".max_duration_s: must be a positive whole multiple of the control period");
      }
    }
    ticks_.push_back(t);
  }
  history_.reserve(modes_.size());
  history_.push_back({0, 0.0});
}

bool ModeSequencer::Update(long long j, const Measurement& measurement) {
  if (active_ + 1 == modes_.size()) return false;  // the last mode never ends
  const ModeSpec& m = modes_[active_];
  const Ticks& t = ticks_[active_];
  bool done = t.max >= 0 && j - start_sample_ >= t.max;
  if (m.exit) {
    const ModeExit& e = *m.exit;
    bool holds = false;
    if (e.wheel_at_bias) {
      holds = SpinUpCondition(e.wheel_at_bias->tolerance_fraction, measurement.wheel_momentum_Nms, bias_momentum_Nms_);
    } else if (e.nadir_captured) {
      holds = CaptureCondition(e.nadir_captured->pointing_rad, e.nadir_captured->rate_below_rad_s,
                               EstimatedQ_OB(measurement), measurement.w_BO_B_rad_s);
    } else {
      const Eigen::Vector3d& w = e.frame == RateFrame::kInertial ? measurement.w_BI_B_rad_s : measurement.w_BO_B_rad_s;
      holds = w.norm() < e.rate_below_rad_s;
    }
    if (holds) {
      if (below_since_ < 0) below_since_ = j;
      done = done || j - below_since_ >= t.hold;
    } else {
      below_since_ = -1;
    }
  }
  if (!done) return false;
  const double t_s = static_cast<double>(j) * period_s_;
  history_.back().end_s = t_s;
  ++active_;
  start_sample_ = j;
  below_since_ = -1;
  history_.push_back({active_, t_s});
  return true;
}

}  // namespace magsim
