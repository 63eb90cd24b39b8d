#include "loop_flight_modes.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "control/bdot_gain.hpp"
#include "dynamics/ideal_with_rods_actuators.hpp"
#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "core/time.hpp"

namespace magsim {

bool FliesFlightModes(const ScenarioConfig& c) { return !c.flight.modes.empty() || c.flight.unloading.has_value(); }

double EpochMeanMotion_rad_s(OrbitPropagator& orbit) {
  const OrbitState s0 = orbit.At(0.0);
  const double a_m = 1.0 / (2.0 / s0.r_I_m.norm() - s0.v_I_m_s.squaredNorm() / kEarthMu_m3_s2);
  return std::sqrt(kEarthMu_m3_s2 / (a_m * a_m * a_m));
}

double ResolveBdotGain(const ScenarioConfig& c, OrbitPropagator& orbit, const Eigen::Matrix3d& inertia,
                       const FieldSource& truth) {
  const FlightModesConfig& f = c.flight;
  if (!f.HasBdot() || f.bdot.variant == BdotVariant::kBangBang) return std::nan("");
  if (!f.bdot.gain_avanzini_giulietti) return f.bdot.gain;
  const double n_rad_s = EpochMeanMotion_rad_s(orbit);
  const OrbitState s0 = orbit.At(0.0);
  const Eigen::Vector3d g1 = truth.DegreeOneAtEpoch_nT();
  const Eigen::Vector3d axis_I = R_IE(GreenwichMeanSiderealAngle(c.epoch)) * DipoleAxis_E(g1[0], g1[1], g1[2]);
  const double xi_m = OrbitToMagneticEquatorAngle_rad(s0.r_I_m.cross(s0.v_I_m_s), axis_I);
  return AvanziniGiuliettiGain_Nms(n_rad_s, SmallestPrincipalInertia_kgm2(inertia), xi_m);
}

void AddFlightModes(const ScenarioConfig& c, std::size_t index, double bdot_gain, const Eigen::Matrix3d& inertia,
                    double mean_motion_rad_s, Loop& L) {
  const FlightModesConfig& f = c.flight;
  std::vector<ModeSpec> modes = f.modes;
  if (modes.empty()) modes.push_back(ModeSpec{"pd", ModeLaw::kPd});  // only `unloading`: one pd mode
  const long long control_ratio = c.StepsPerControlSample();
  const double period_s = c.step_s * static_cast<double>(control_ratio);
  // The B-dot law commands within the loop's rods (actuators.rods: axes and per-axis limits).
  RodSet rods;
  for (int i = 0; i < 3; ++i) {
    rods.present[i] = c.actuators.rod_axes[i];
    rods.max_dipole_Am2[i] = c.actuators.max_rod_dipole_Am2[i];
  }
  const bool ideal = c.loops[index].ideal;
  std::optional<WheelUnloading> unloading;
  if (f.unloading && !ideal) unloading.emplace(*f.unloading, inertia, mean_motion_rad_s);
  auto law = std::make_unique<FlightModesLaw>(ModeSequencer(std::move(modes), period_s),
                                              BdotParameters{f.bdot.variant, std::isfinite(bdot_gain) ? bdot_gain : 0.0, period_s}, rods,
                                              std::move(unloading), MakePdAttitudeLaw(c));
  L.modes = law.get();
  L.law = std::move(law);
  if (ideal && f.HasBdot()) {
    L.actuators = std::make_unique<IdealWithRodsActuators>(c.actuators, control_ratio);
    L.rods_off_when_sampling = c.actuators.rod_duty_cycle < 1.0;
  }
}

}  // namespace magsim
