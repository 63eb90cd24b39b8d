# A 3U CubeSat without a wheel (magnetorquers only, as most CubeSats fly): B-dot detumbling from
# about 10 °/s per axis, then three-axis nadir pointing with the rods alone, by the magnetic-only law
# m = b × T_c / |b|² on the quaternion PD demand (control/laws/magnetic_only.hpp; Lovera & Astolfi,
# Automatica 40(8), 2004). A magnetic torque has no component along the field, so the attitude is
# held only on average over the orbit: docs/control_laws.md "Magnetic-only pointing" and the
# accuracy measured there. Values without a source are marked "(chosen)".

epoch: 2020-06-01T00:00:00Z
duration_s: 86400                # 24 h: detumbling takes a few orbits at 0.2 A·m², capture a few more
step_s: 0.5

orbit:
  altitude_km: 450               # (chosen) a typical ISS-deployment altitude band
  inclination_deg: 51.6          # ISS deployment orbit
  raan_deg: 0
  arg_latitude_deg: 0

spacecraft:
  # A 3U CubeSat's principal inertia [kg·m²] (z along the long axis): nadir pointing with z down is
  # then gravity-gradient stable in roll and pitch (I_x, I_y > I_z).
  inertia_kgm2: [0.03, 0.03, 0.01]
  initial_attitude_deg: [0, 0, 0]
  initial_rate_deg_s: [10, -10, 10]     # about 10 °/s per axis (w_BO_B)
  initial_wheel_momentum_Nms: 0         # no wheel

controller:
  # Not flown (no pd mode); the section is required and gives the control period.
  roll:  {P: 1.0e-6, D_s: 2000, N_rad_s: 1}
  pitch: {P: 1.5e-6, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 1.5e-6, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
  derivative_on: measurement

commands:
  - {time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}   # nadir: the orbital frame itself

modes:
  # Detumbled: |w_BI_B| below 0.5 °/s for 5 min (a detumbled body turns at ≈ 2n = 0.13 °/s).
  - {name: detumble, law: bdot, exit: {rate_below_deg_s: 0.5, for_s: 300, frame: inertial}}
  - {name: point, law: quaternion_pd}

bdot:
  variant: normalized
  gain: avanzini_giulietti

quaternion_pd:
  gains: magnetic_only           # K = ε² k_p J, C = ε k_v J (Lovera & Astolfi's ε-scaled PD)
  # (chosen) ε = 0.1 as magnetic_only.hpp's default; k_p 20× and k_v 4× its defaults: ω_n =
  # ε √(k_p γ/2) ≈ 3.7e-4 rad/s at γ = 0.67, a third of n (the defaults leave yaw 53° off after 18 h).
  # Ten times more (ε = 1, k_p = 1e-3) is unstable: the loop must stay slow against the field's turn.
  epsilon: 0.1
  k_p_1_s2: 4.0e-5
  k_v_1_s: 8.0e-3
  gyroscopic_compensation: false
  target: orbital

actuators:
  rods: {axes: [x, y, z], max_dipole_Am2: 0.2}   # three rods, 0.2 A·m² each (e.g. ISIS iMTQ)
  wheel: {present: false}

allocation:
  method: perpendicular          # m = b × T_c / |b|²: the demand's part perpendicular to b, nothing else

disturbances:
  gravity_gradient: true         # z nadir is gravity-gradient stable in roll and pitch (I_x, I_y > I_z)
  # (chosen) none. The ε-slow law holds so little stiffness (K = ε² k_p J = 1.2e-8 N·m) that a residual
  # dipole of 2e-4 A·m² per axis (torque ≈ 1.4e-8 N·m) already leaves the nadir axis 8° off on average
  # (docs/control_laws.md "Magnetic-only pointing").
  residual_dipole_Am2: [0, 0, 0]

field:
  truth: {model: IGRF13, kind: reference}

loops:
  - {name: dipole, actuation: allocation, model: {model: IGRF13, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF13, kind: reference}}
  - {name: mag, actuation: allocation, field: magnetometer}

output:
  log_interval_s: 10
  log_digits: 9

metrics:
  settling_band_deg: 1.0
  convergence_tolerance_deg: 5.0
