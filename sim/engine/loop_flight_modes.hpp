#pragma once
/// Flight modes on the loop stages (issue 11): with a `modes` list (or only `unloading`), every loop's
/// control law becomes a FlightModesLaw (control/flight_modes.hpp) wrapping the paper's PD law, and an
/// ideal loop's actuators fly the B-dot dipole through its rods (dynamics/ideal_with_rods_actuators.hpp).
/// Without those keys nothing changes. The step loop fills Measurement::w_BO_B_rad_s and
/// wheel_momentum_Nms for these loops at every control sample.
#include <cstddef>

#include <Eigen/Core>

#include "orbits/orbit_propagator.hpp"
#include "sim/engine/field_source.hpp"
#include "sim/engine/loop_stages.hpp"
#include "sim/engine/scenario_config.hpp"

namespace magsim {

/// True when the configuration flies flight modes (`modes` or `unloading` given).
bool FliesFlightModes(const ScenarioConfig& config);

/// The B-dot gain the bdot modes fly: bdot.gain, or for gain: avanzini_giulietti
/// k* = 2 n (1 + sin ξ_m) J_min (control/bdot_gain.hpp) with n = sqrt(μ/a³), a from the epoch state by
/// vis-viva (the circular orbit's n exactly), and ξ_m between the orbit normal at the epoch and the
/// truth model's degree-1 dipole axis rotated to I at the epoch. NaN without a bdot mode or for
/// bang_bang (no gain). inertia_kgm2: the scaled body inertia. Calls orbit.At(0) once.
double ResolveBdotGain(const ScenarioConfig& config, OrbitPropagator& orbit, const Eigen::Matrix3d& inertia_kgm2,
                       const FieldSource& truth);

/// n = sqrt(μ/a³) with a from the epoch state by vis-viva (the circular orbit's n exactly) [rad/s].
/// Calls orbit.At(0) once.
double EpochMeanMotion_rad_s(OrbitPropagator& orbit);

/// Replaces loop `index`'s law by the flight-mode law (bdot_gain as resolved above) and, for an ideal
/// loop with a bdot mode, its actuators. Unloading applies to allocation loops only: an ideal loop's
/// wheel is not modelled. The pitch_offset unloading's flight software knows inertia_kgm2 (the scaled
/// body inertia) and mean_motion_rad_s (EpochMeanMotion_rad_s). Throws InputError for bad limits or a
/// bad mode list.
void AddFlightModes(const ScenarioConfig& config, std::size_t index, double bdot_gain,
                    const Eigen::Matrix3d& inertia_kgm2, double mean_motion_rad_s, Loop& loop);

}  // namespace magsim
