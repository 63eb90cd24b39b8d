#pragma once
/// The flight-mode switch of one loop's flight software as a control-law stage
/// (control/laws/control_law.hpp): the mode sequencer (mode_sequencer.hpp) picks the active mode at
/// every control sample j from the estimated body rate, then the law of that mode runs — each mode
/// has its own law, built from the registry (control/laws/law_registry.hpp):
///   detumbling laws (bdot)  no torque demand, a dipole commanded directly (the allocation passes it
///                           through; the wheel holds its speed); spin_up adds the wheel's spin-up
///                           torque as T_c,y;
///   pointing laws (pd)      T_c, with the wheel unloading (control/laws/unloading.hpp) as an
///                           additive law: pitch_offset adds its reference offset to the command,
///                           cross_product adds its dumping dipole as m_direct (the rods' limits apply
///                           to the sum).
/// Entering a mode restarts its law (Restart): the PD's filter as at t = 0 from the estimated
/// attitude of that sample, B-dot's reading history. Inputs: the Measurement for the exits (rates,
/// wheel momentum, estimated attitude) and what the laws read. Never throws after construction; no heap
/// allocation per sample.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "control/laws/control_law.hpp"
#include "control/laws/unloading.hpp"
#include "control/modes/mode_sequencer.hpp"

namespace magsim {

class FlightModesLaw final : public ControlLaw {
 public:
  /// `laws[i]` flies mode i of the sequencer; `unloading` runs in pointing modes (none: no unloading).
  FlightModesLaw(ModeSequencer sequencer, std::vector<std::unique_ptr<ControlLaw>> laws,
                 std::optional<WheelUnloading> unloading);

  /// Samples must come in order, one per control period (the sequencer counts them).
  LawOutput Sample(const Measurement& measurement, const Eigen::Vector3d& command_rad, double time_s) override;
  void Restart(const Measurement& measurement) override;
  const ModeSequencer& sequencer() const { return sequencer_; }

 private:
  ModeSequencer sequencer_;
  std::vector<std::unique_ptr<ControlLaw>> laws_;
  std::optional<WheelUnloading> unloading_;
  long long sample_{0};  ///< index j of the next control sample
};

}  // namespace magsim
