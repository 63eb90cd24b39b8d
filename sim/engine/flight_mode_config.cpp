#include "flight_mode_config.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/constants.hpp"
#include "sim/engine/scenario_config.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim {
namespace {

// Durations must fall on control samples, so that a mode exits on an exact tick: the same
// whole-multiple rule as the scenario's other periods.
bool OnSampleGrid(double x, double period) {
  const double n = std::round(x / period);
  return std::fabs(n * period - x) <= 1e-9 * std::max(1.0, std::fabs(x));
}

bool IsWord(const std::string& s) {
  bool ok = !s.empty();
  for (char ch : s) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
  return ok;
}

ModeSpec ReadMode(YamlReader e, bool last, double period_s, const std::vector<ModeSpec>& earlier) {
  ModeSpec m;
  m.name = e.RequiredString("name");
  e.Require(IsWord(m.name), "name", "must be a non-empty word of letters, digits, _ or -");
  for (const ModeSpec& other : earlier) e.Require(other.name != m.name, "name", "must be unique");
  m.law = e.Choice("law", "", {"bdot", "pd"}) == "bdot" ? ModeLaw::kBdot : ModeLaw::kPd;
  const std::string period_rule = "must be a whole multiple of the control period (" + std::to_string(period_s) + " s)";
  if (e.Has("exit")) {
    if (last) e.Fail("exit", "the last mode never ends: remove its exit");
    YamlReader x = e.Section("exit");
    m.has_rate_exit = true;
    const double below_deg_s = x.RequiredNumber("rate_below_deg_s");
    x.Require(std::isfinite(below_deg_s) && below_deg_s > 0.0 && below_deg_s <= 360.0, "rate_below_deg_s",
              "must be in (0, 360] °/s");
    m.rate_below_rad_s = below_deg_s * kDegToRad;
    m.for_s = x.Number("for_s", 0.0);
    x.Require(std::isfinite(m.for_s) && m.for_s >= 0.0 && m.for_s <= 1e8, "for_s", "must be in [0, 1e8] s");
    x.Require(OnSampleGrid(m.for_s, period_s), "for_s", period_rule);
    m.frame = x.Choice("frame", "inertial", {"inertial", "orbital"}) == "orbital" ? RateFrame::kOrbital
                                                                                  : RateFrame::kInertial;
    x.RejectUnknownKeys();
  }
  if (e.Has("max_duration_s")) {
    if (last) e.Fail("max_duration_s", "the last mode never ends: remove its max_duration_s");
    m.max_duration_s = e.Number("max_duration_s", 0.0);
    e.Require(std::isfinite(m.max_duration_s) && m.max_duration_s > 0.0 && m.max_duration_s <= 1e8,
              "max_duration_s", "must be in (0, 1e8] s");
    e.Require(OnSampleGrid(m.max_duration_s, period_s), "max_duration_s", period_rule);
  }
  if (!last && !m.has_rate_exit && !std::isfinite(m.max_duration_s)) {
    e.Fail("exit", "every mode but the last needs exit {rate_below_deg_s, for_s, frame} and/or max_duration_s");
  }
  e.RejectUnknownKeys();
  return m;
}

void ReadBdot(YamlReader b, const ActuatorLimits& limits, BdotConfig& out) {
  out.variant_name = b.Choice("variant", "classic", {"classic", "normalized", "bang_bang"});
  out.variant = out.variant_name == "classic"      ? BdotVariant::kClassic
                : out.variant_name == "normalized" ? BdotVariant::kNormalized
                                                   : BdotVariant::kBangBang;
  if (out.variant == BdotVariant::kBangBang) {
    if (b.Has("gain")) b.Fail("gain", "bang_bang has no gain (it commands ±actuators.rods.max_dipole_Am2)");
    bool finite = true;  // on every rod axis: bang_bang commands ± the limit there
    for (int i = 0; i < 3; ++i) finite = finite && (!limits.rod_axes[i] || std::isfinite(limits.max_rod_dipole_Am2[i]));
    b.Require(finite, "variant", "bang_bang needs a finite actuators.rods.max_dipole_Am2 (it commands ± that limit)");
  } else {
    if (!b.Has("gain")) b.Fail("gain", "is required for the classic and normalized variants");
    if (b.String("gain", "") == "avanzini_giulietti") {
      b.Require(out.variant == BdotVariant::kNormalized, "gain",
                "avanzini_giulietti is the normalized variant's gain k* (use a number for classic)");
      out.gain_avanzini_giulietti = true;
    } else {
      out.gain = b.Number("gain", 0.0);
      b.Require(std::isfinite(out.gain) && out.gain > 0.0 && out.gain <= 1e12, "gain",
                out.variant == BdotVariant::kClassic ? "must be in (0, 1e12] A·m²·s/T (or see bdot.variant)"
                                                     : "must be in (0, 1e12] N·m·s, or avanzini_giulietti");
    }
  }
  b.RejectUnknownKeys();
}

}  // namespace

bool FlightModesConfig::HasBdot() const {
  for (const ModeSpec& m : modes) {
    if (m.law == ModeLaw::kBdot) return true;
  }
  return false;
}

void ReadFlightModeSections(YamlReader& r, ScenarioConfig& c) {
  const double period_s = c.step_s * c.StepsPerControlSample();
  FlightModesConfig& f = c.flight;
  if (r.Has("modes")) {
    auto list = r.List("modes");
    if (list.empty()) r.Fail("modes", "needs at least one entry {name, law, exit}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      f.modes.push_back(ReadMode(list[i], i + 1 == list.size(), period_s, f.modes));
    }
  }
  if (r.Has("bdot")) {
    if (!f.HasBdot()) r.Fail("bdot", "is used only by modes with law: bdot, and there are none");
    ReadBdot(r.Section("bdot"), c.actuators, f.bdot);
  } else if (f.HasBdot()) {
    r.Fail("bdot", "a mode has law: bdot: give bdot {variant, gain}");
  }
  if (r.Has("unloading")) {
    YamlReader u = r.Section("unloading");
    UnloadingParameters p;
    p.method = u.Choice("method", "cross_product", {"cross_product", "pitch_offset"}) == "pitch_offset"
                   ? UnloadingMethod::kPitchOffset
                   : UnloadingMethod::kCrossProduct;
    p.gain_per_s = u.RequiredNumber("gain_per_s");
    u.Require(std::isfinite(p.gain_per_s) && p.gain_per_s >= 0.0 && p.gain_per_s <= 1.0, "gain_per_s",
              "must be in [0, 1] 1/s");
    p.target_momentum_Nms = u.Number("target_momentum_Nms", 0.0);
    u.Require(std::isfinite(p.target_momentum_Nms) &&
                  std::fabs(p.target_momentum_Nms) <= std::min(1e6, c.actuators.max_wheel_momentum_Nms),
              "target_momentum_Nms", "must be finite and within ±actuators.wheel.max_momentum_Nms (and ±1e6)");
    if (p.method == UnloadingMethod::kPitchOffset) {
      const double max_offset_deg = u.Number("max_offset_deg", 5.0);
      u.Require(std::isfinite(max_offset_deg) && max_offset_deg > 0.0 && max_offset_deg <= 30.0, "max_offset_deg",
                "must be in (0, 30] deg");
      p.max_offset_rad = max_offset_deg * kDegToRad;
      // The law's lever is the plant's gravity-gradient pitch torque 3n²(I_x − I_z) (control/unloading.hpp).
      const std::array<double, 9>& I = c.spacecraft.inertia_kgm2;
      u.Require(c.disturbances.gravity_gradient, "method",
                "pitch_offset unloads through the gravity-gradient pitch torque: needs disturbances.gravity_gradient: true");
      u.Require(std::fabs(I[0] - I[8]) >= 1e-3 * std::max(I[0], I[8]), "method",
                "pitch_offset needs I_x and I_z to differ by at least 0.1 % (its lever is 3n²(I_x − I_z))");
    } else if (u.Has("max_offset_deg")) {
      u.Fail("max_offset_deg", "is used only by method: pitch_offset");
    }
    u.RejectUnknownKeys();
    f.unloading = p;
  }
}

}  // namespace magsim
