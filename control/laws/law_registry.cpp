// The control-law registry (law_registry.hpp): one line per law.
#include "control/laws/law_registry.hpp"

#include "control/laws/bdot_law.hpp"
#include "control/laws/momentum_bias_law.hpp"
#include "control/laws/pd_attitude_law.hpp"
#include "control/laws/quaternion_attitude_law.hpp"
#include "control/laws/spin_up_law.hpp"
#include "core/check.hpp"

namespace magsim {
namespace {

std::unique_ptr<ControlLaw> MakePd(const LawContext& c) {
  return std::make_unique<PdAttitudeLaw>(c.controller.gains, c.control_period_s,
                                         c.controller.derivative_on == DerivativeOn::kMeasurement,
                                         c.initial_attitude_rad);
}

std::unique_ptr<ControlLaw> MakeQuaternionPd(const LawContext& c) {
  return std::make_unique<QuaternionAttitudeLaw>(c.quaternion_pd, c.inertia_kgm2);
}

std::unique_ptr<ControlLaw> MakeBdot(const LawContext& c) { return std::make_unique<BdotLaw>(c.bdot, c.rods); }

std::unique_ptr<ControlLaw> MakeSpinUp(const LawContext& c) {
  return std::make_unique<SpinUpLaw>(c.spin_up, c.bdot, c.rods);
}

std::unique_ptr<ControlLaw> MakeMomentumBias(const LawContext& c) { return std::make_unique<MomentumBiasLaw>(c.momentum_bias); }

}  // namespace

const std::array<ControlLawEntry, 5> kControlLaws{{
    {"bdot", "B-dot detumbling through the rods (section `bdot`)", LawRole::kDetumble, &MakeBdot},
    {"pd", "the paper's filtered PD on the estimated 3-2-1 angles (section `controller`)", LawRole::kPointing, &MakePd},
    {"quaternion_pd", "large-angle quaternion feedback u = −K q_e − C ω_e to a target (section `quaternion_pd`)",
     LawRole::kPointing, &MakeQuaternionPd},
    {"spin_up", "wheel spin-up to a bias momentum, B-dot through the rods alongside (sections `spin_up`, `bdot`)",
     LawRole::kDetumble, &MakeSpinUp},
    {"momentum_bias", "pitch-momentum-bias nadir pointing: roll/yaw by the rods through the bias, pitch by the wheel "
                      "(section `momentum_bias`)",
     LawRole::kPointing, &MakeMomentumBias},
}};

const ControlLawEntry& LawNamed(std::string_view name) {
  for (const ControlLawEntry& e : kControlLaws) {
    if (e.name == name) return e;
  }
  MAGSIM_CHECK(false, "no control law of that name in the registry");
}

}  // namespace magsim
