# Momentum-bias acquisition: a 50 kg-class microsatellite with one wheel on y_B and torque rods
# leaves its launcher tumbling at a few °/s and flies detumble → wheel spin-up → nadir capture with
# the classic pitch-momentum-bias scheme (control/laws/momentum_bias.hpp; Sidi 1997 ch. 7):
#   detumble  B-dot (section `bdot`) until |w_BI_B| has stayed below 0.3 °/s for 5 min;
#   spin_up   the wheel turns up to h_b = −0.1 N·m·s (along +orbit normal once captured) while B-dot
#             removes the reaction from the body, until h_w has stayed within 2 % of h_b for 60 s;
#   capture   momentum_bias: roll/yaw through the bias by the x/z rods, pitch by the wheel, until z_B
#             has stayed within 5° of nadir with |w_BO_B| < 0.057 °/s for 10 min;
#   point     the same law, for the rest of the run.
# Wheel unloading (cross_product) holds h_w at the bias in capture and point: without it the rods'
# y torque, which Eq. 24 gives to the wheel, leaves h_w at −0.19 N·m·s instead of −0.1.
# Values no source fixes are marked "(chosen)". Measured times and errors: docs/flight_modes.md.

epoch: 2016-01-01T00:00:00Z
duration_s: 21600                # (chosen) 6 h: detumbling, spin-up and capture fit in it
step_s: 1.0                      # (chosen) nutation period 2π/ω_nut ≈ 112 s: 1 s resolves it

orbit:
  altitude_km: 500
  inclination_deg: 45            # (chosen) B_y stays well away from 0 (a polar orbit weakens roll/yaw control)
  raan_deg: 0
  arg_latitude_deg: 0

spacecraft:
  inertia_kgm2: [2.0, 1.8, 1.6]  # (chosen) principal moments of a ~50 kg microsatellite [kg·m²]
  initial_attitude_deg: [20, -10, 30]   # (chosen) anywhere: B-dot does not need the attitude
  initial_rate_deg_s: [2, -3, 1.5]      # (chosen) a few °/s after separation (w_BO_B)
  initial_wheel_momentum_Nms: 0         # the wheel is still at separation

controller:
  # Unused by these laws (no mode flies pd) but the section is required; the paper's form.
  roll:  {P: 1.0e-4, D_s: 2000, N_rad_s: 1}
  pitch: {P: 1.0e-4, D_s: 2000, N_rad_s: 1}
  yaw:   {P: 1.0e-4, D_s: 2000, N_rad_s: 1}
  control_period_s: 1.0

commands:
  - {time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}   # nadir (momentum_bias always points nadir)

modes:
  # A detumbled body follows the field's rotation at |w_BI| ≈ 2n = 0.13 °/s, so the threshold sits above it.
  - {name: detumble, law: bdot, exit: {rate_below_deg_s: 0.3, for_s: 300, frame: inertial}, max_duration_s: 10800}
  - {name: spin_up, law: spin_up, exit: {wheel_at_bias: {tolerance_fraction: 0.02, for_s: 60}}, max_duration_s: 3600}
  - {name: capture, law: momentum_bias, exit: {nadir_captured: {pointing_deg: 5, rate_below_deg_s: 0.057, for_s: 600}}}
  - {name: point, law: momentum_bias}

bdot:
  variant: normalized            # Avanzini & Giulietti, J. Guid. Control Dyn. 35(4), 2012
  gain: avanzini_giulietti       # k* = 2 n (1 + sin ξ_m) J_min

spin_up:
  bias_momentum_Nms: -0.1        # (chosen) h ≫ n I (1.1e-3 · 2 = 2e-3 N·m·s): ω_nut = h/√(I_x I_z) = 0.056 rad/s
  gain_1_s: 0.01                 # (chosen) a 100 s approach to the bias
  max_torque_Nm: 2.0e-4          # (chosen) a 500 s ramp: the body's reaction stays within what B-dot removes

momentum_bias:
  bias_momentum_Nms: -0.1        # the spin-up's bias
  precession_rate_1_s: 1.0e-3    # (chosen) σ: the slow roll/yaw mode decays in ~1000 s
  # (chosen) d: nutation decay d (I_x + I_z)/(2 I_x I_z) − σ = 0.0103 1/s (gain condition d > 1.8e-3)
  nutation_damping_Nms_rad: 0.02
  pitch_stiffness_Nm_rad: 1.0e-3 # (chosen) pitch ω_n = √(k_θ/I_y) = 0.024 rad/s
  pitch_damping_Nms_rad: 0.06    # (chosen) ζ = d_θ / (2 √(k_θ I_y)) = 0.71

# (chosen) k_u = 1e-3 1/s: at 3e-4 the wheel is still 0.4 % off the bias after 6 h, at 1e-4 15 %
# (measured), and the law's gains assume |h_w| = |h_b|.
unloading:
  gain_per_s: 1.0e-3
  target_momentum_Nms: -0.1      # the bias

actuators:
  rods:
    axes: [x, y, z]              # B-dot uses all three; the pointing law's Eq. 24 uses x and z
    max_dipole_Am2: 10           # (chosen) a microsatellite's torque rods
  wheel: {max_torque_Nm: 0.01, max_momentum_Nms: 0.5}   # (chosen) a small momentum wheel

allocation:
  method: eq24
  singular_fraction: 1.0e-3
  limit_rods: true               # the wheel closes y against the limited rods (configs/detumble_then_point.yaml)

disturbances:
  gravity_gradient: true

field:
  truth: {model: IGRF12, kind: reference}

loops:
  - {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}

output:
  log_interval_s: 10
  log_digits: 9

metrics:
  convergence_tolerance_deg: 1.0
