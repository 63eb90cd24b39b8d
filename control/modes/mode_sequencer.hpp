#pragma once
/// Flight modes flown in order: each mode names its law and, except the last, how it
/// ends. The sequencer is evaluated once per control sample j (time t_j = j·T_s, an integer tick, no
/// accumulated sum) with the body rate of that sample:
///   rate exit   the mode ends at the first sample j at which |w| < rate_below has held at every
///               sample since j0 and (j − j0)·T_s ≥ for_s (j0 = the first of those samples); for_s = 0
///               ends it at the first sample below. A sample at or above the threshold resets j0.
///   max time    the mode ends at the first sample j with (j − j_start)·T_s ≥ max_duration_s.
/// Either may end the mode (whichever comes first). Both durations are held as integer sample
/// counts, computed once (they must be whole multiples of T_s; the config loader checks), so the exit
/// sample is exact. The next mode starts at the exit sample: its law runs from that sample on.
/// The last mode never ends. Never throws after construction; no heap allocation in Update.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>
#include <array>
#include <optional>

#include "control/laws/law_registry.hpp"
#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

enum class RateFrame { kInertial, kOrbital };  ///< |w_BI_B| or |w_BO_B|
inline constexpr std::array<EnumName<RateFrame>, 2> kRateFrameNames{
    {{RateFrame::kInertial, "inertial"}, {RateFrame::kOrbital, "orbital"}}};

/// A mode's exit on the body rate (`modes[].exit`).
struct RateExit {
  double rate_below_rad_s{0.0};      ///< threshold, > 0 [rad/s]
  double for_s{0.0};                 ///< hold time, ≥ 0, a multiple of T_s [s]
  RateFrame frame{RateFrame::kInertial};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("rate_below_deg_s", rate_below_rad_s).Unit(units::kDegreesPerSecond).In(Range::LeftOpen(0, 360)).Required()
          .Doc("the mode ends once |w| has stayed below this for for_s"));
    v(Number("for_s", for_s).Unit(units::kSeconds).In(Range::Closed(0, 1e8)).Doc("hold time; a whole multiple of the control period"));
    v(Enum("frame", frame, kRateFrameNames)
          .Doc("|w_BI_B| (inertial) or |w_BO_B| (orbital); a detumbled body still turns at about 2n inertially"));
  }
};

struct ModeSpec {
  std::string name;                  ///< unique, names the mode in logs and summaries
  const ControlLawEntry* law{&kControlLaws[0]};
  std::optional<RateExit> exit;      ///< `exit`, when given
  double max_duration_s{std::numeric_limits<double>::infinity()};  ///< > 0, a multiple of T_s, or inf [s]
  bool max_duration_given{false};

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(String("name", name).Word().Required().Rule("it names the mode in logs").Doc("the mode's name"));
    v(Choice("law", law, kControlLaws).Required().Doc("the law flown in this mode"));
    v(OptionalSection("exit", exit).Doc("exit on the body rate; every mode but the last needs exit and/or max_duration_s"));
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
  /// Throws InputError for an empty list, a non-positive period, or a duration that is not a whole
  /// multiple of the period (the loader reports those with file:line first).
  ModeSequencer(std::vector<ModeSpec> modes, double sample_period_s);

  /// Sample j with the rates of that sample [rad/s]; returns true when the mode changed at j (the
  /// new mode applies from j on). Samples must be given in order j = 0, 1, 2, …
  bool Update(long long sample, double rate_inertial_rad_s, double rate_orbital_rad_s);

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
  std::size_t active_{0};
  long long start_sample_{0};
  long long below_since_{-1};  ///< j0, −1 when the last sample was not below
  std::vector<ModeInterval> history_;
};

}  // namespace magsim
