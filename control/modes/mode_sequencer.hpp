#pragma once
/// Flight modes flown in order: each mode names its law and, except the last, how it
/// ends. The sequencer is evaluated once per control sample j (time t_j = j·T_s, an integer tick, no
/// accumulated sum) with the flight software's measurement of that sample. A mode's `exit` is one of
/// three conditions, each of which must hold at every sample since j0 with (j − j0)·T_s ≥ for_s
/// (j0 = the first of those samples; for_s = 0 ends the mode at the first sample it holds; a sample
/// at which it fails resets j0):
///   rate            |w| < rate_below, w = w_BI_B or w_BO_B (frame);
///   wheel_at_bias   |h_w − h_b| ≤ tolerance_fraction · |h_b| (control/laws/acquisition_exit.hpp
///                   SpinUpCondition), h_b = spin_up.bias_momentum_Nms, h_w the tachometer reading;
///   nadir_captured  angle(z_B, z_O) ≤ pointing AND |w_BO_B| < rate_below (CaptureCondition), from
///                   the estimated attitude: only the nadir axis is asked for, since a momentum bias
///                   corrects yaw at the slow precession rate (control/laws/momentum_bias.hpp).
///   max time        the mode ends at the first sample j with (j − j_start)·T_s ≥ max_duration_s.
/// Either the exit or the max time may end the mode (whichever comes first). Both durations are held
/// as integer sample counts, computed once (they must be whole multiples of T_s; the config loader
/// checks), so the exit sample is exact. The next mode starts at the exit sample: its law runs from
/// that sample on. The last mode never ends. Never throws after construction; no heap allocation in
/// Update.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>
#include <array>
#include <optional>

#include "control/laws/law_registry.hpp"
#include "sensors/measurement.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

enum class RateFrame { kInertial, kOrbital };  ///< |w_BI_B| or |w_BO_B|
inline constexpr std::array<EnumName<RateFrame>, 2> kRateFrameNames{
    {{RateFrame::kInertial, "inertial"}, {RateFrame::kOrbital, "orbital"}}};

/// `exit: {wheel_at_bias: …}`: the spin-up is done once the wheel is near the bias.
struct WheelAtBiasExit {
  double tolerance_fraction{0.05};   ///< |h_w − h_b| ≤ this · |h_b| [-], in (0, 0.5]
  double for_s{0.0};                 ///< hold time, a multiple of T_s [s], in [0, 1e5]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("tolerance_fraction", tolerance_fraction).In(Range::LeftOpen(0, 0.5))
          .Doc("the wheel is at the bias when |h_w − h_b| ≤ this · |h_b| (h_b = spin_up.bias_momentum_Nms)"));
    v(Number("for_s", for_s).Unit(units::kSeconds).In(Range::Closed(0, 1e5)).Doc("hold time; a whole multiple of the control period"));
  }
};

/// `exit: {nadir_captured: …}`: the nadir axis is captured.
struct NadirCapturedExit {
  double pointing_rad{0.0};          ///< angle(z_B, z_O) at most this [rad], in (0, π]
  double rate_below_rad_s{0.0};      ///< |w_BO_B| below this [rad/s], in (0, 0.5]
  double for_s{0.0};                 ///< hold time, a multiple of T_s [s], in [0, 1e5]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("pointing_deg", pointing_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 180)).Required()
          .Doc("the angle between z_B and nadir z_O (estimated attitude) must be at most this"));
    v(Number("rate_below_deg_s", rate_below_rad_s).Unit(units::kDegreesPerSecond).In(Range::LeftOpen(0, 28.6))
          .Required().Doc("and |w_BO_B| below this"));
    v(Number("for_s", for_s).Unit(units::kSeconds).In(Range::Closed(0, 1e5)).Doc("hold time; a whole multiple of the control period"));
  }
};

/// A mode's exit (`modes[].exit`): on the body rate (the keys rate_below_deg_s, for_s, frame), or one
/// of the acquisition conditions as a sub-section (wheel_at_bias, nadir_captured).
struct ModeExit {
  double rate_below_rad_s{0.0};      ///< rate exit: threshold, > 0 [rad/s]
  double for_s{0.0};                 ///< rate exit: hold time, ≥ 0, a multiple of T_s [s]
  RateFrame frame{RateFrame::kInertial};
  std::optional<WheelAtBiasExit> wheel_at_bias;
  std::optional<NadirCapturedExit> nadir_captured;

  bool IsRate() const { return !wheel_at_bias && !nadir_captured; }
  /// The hold of whichever condition this is [s].
  double hold_s() const { return wheel_at_bias ? wheel_at_bias->for_s : nadir_captured ? nadir_captured->for_s : for_s; }
  /// The key of hold_s() under the exit, for messages.
  const char* hold_key() const {
    return wheel_at_bias ? "wheel_at_bias.for_s" : nadir_captured ? "nadir_captured.for_s" : "for_s";
  }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(OptionalSection("wheel_at_bias", wheel_at_bias)
          .Doc("exit once the wheel momentum is at spin_up.bias_momentum_Nms (mode law spin_up); instead of the rate keys"));
    v(OptionalSection("nadir_captured", nadir_captured)
          .Doc("exit once z_B points at nadir with a small rate relative to O; instead of the rate keys"));
    // The rate keys come after the sub-sections, so an exit of another kind refuses them by name and
    // a rate exit echoes exactly as before the acquisition kinds existed.
    v.When(IsRate(), "modes[].exit without wheel_at_bias or nadir_captured", [&] {
      v(Number("rate_below_deg_s", rate_below_rad_s).Unit(units::kDegreesPerSecond).In(Range::LeftOpen(0, 360)).Required()
            .Doc("the mode ends once |w| has stayed below this for for_s"));
      v(Number("for_s", for_s).Unit(units::kSeconds).In(Range::Closed(0, 1e8)).Doc("hold time; a whole multiple of the control period"));
      v(Enum("frame", frame, kRateFrameNames)
            .Doc("|w_BI_B| (inertial) or |w_BO_B| (orbital); a detumbled body still turns at about 2n inertially"));
    });
  }
  void Validate(const schema::Checker& check) const {
    check.Require(!(wheel_at_bias && nadir_captured), "nadir_captured", "give one exit condition (wheel_at_bias or nadir_captured)");
  }
};

struct ModeSpec {
  std::string name;                  ///< unique, names the mode in logs and summaries
  const ControlLawEntry* law{&kControlLaws[0]};
  std::optional<ModeExit> exit;      ///< `exit`, when given
  double max_duration_s{std::numeric_limits<double>::infinity()};  ///< > 0, a multiple of T_s, or inf [s]
  bool max_duration_given{false};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(String("name", name).Word().Required().Rule("it names the mode in logs").Doc("the mode's name"));
    v(Choice("law", law, kControlLaws).Required().Doc("the law flown in this mode"));
    v(OptionalSection("exit", exit).Doc("exit on the body rate, wheel_at_bias or nadir_captured; every mode but the last needs exit and/or max_duration_s"));
    v(Number("max_duration_s", max_duration_s).Unit(units::kSeconds).In(schema::Range::LeftOpen(0, 1e8))
          .Given(&max_duration_given).Doc("the mode ends after this time anyway; a whole multiple of the control period"));
  }
};

/// One flown mode: [start_s, end_s); end_s = NaN while it is still active at the end of the run.
struct ModeInterval {
  std::size_t mode{0};               ///< index into the mode list
  double start_s{0.0};               ///< [s]
  double end_s{std::numeric_limits<double>::quiet_NaN()};  ///< [s]
};

class ModeSequencer {
 public:
  /// Throws InputError for an empty list, a non-positive period, a duration that is not a whole
  /// multiple of the period (the loader reports those with file:line first), or a wheel_at_bias exit
  /// without a bias momentum bias_momentum_Nms < 0 [N·m·s] (spin_up.bias_momentum_Nms).
  ModeSequencer(std::vector<ModeSpec> modes, double sample_period_s,
                double bias_momentum_Nms = std::numeric_limits<double>::quiet_NaN());

  /// Sample j with the flight software's measurement of that sample (rates, wheel momentum,
  /// estimated attitude); returns true when the mode changed at j (the new mode applies from j on).
  /// Samples must be given in order j = 0, 1, 2, …
  bool Update(long long sample, const Measurement& measurement);

  std::size_t active() const { return active_; }
  const ModeSpec& active_spec() const { return modes_[active_]; }
  const std::vector<ModeSpec>& modes() const { return modes_; }
  /// The flown modes so far; reserved at construction (at most one entry per mode).
  const std::vector<ModeInterval>& history() const { return history_; }

 private:
  struct Ticks {
    long long hold{0};        ///< for_s / T_s
    long long max{-1};        ///< max_duration_s / T_s; −1 = none
  };
  std::vector<ModeSpec> modes_;
  std::vector<Ticks> ticks_;
  double period_s_;
  double bias_momentum_Nms_;
  std::size_t active_{0};
  long long start_sample_{0};
  long long below_since_{-1};  ///< j0, −1 when the last sample was not below
  std::vector<ModeInterval> history_;
};

}  // namespace magsim
