# A 3U CubeSat detumbling after deployment from about 10 °/s per axis, then holding its
# attitude with a small wheel. B-dot with the Avanzini–Giulietti gain; every loop flies the sequence.
#
# Inertia: a uniform box of 0.1 × 0.1 × 0.34 m and 4.0 kg (the 3U mass limit of the CubeSat Design
# Specification, Rev. 13): I_x = I_y = m (0.1² + 0.34²)/12 = 0.0419 kg·m², I_z = m (0.1² + 0.1²)/12
# = 0.0067 kg·m² (z along the long axis). Rods: 0.2 A·m², the dipole of common CubeSat
# magnetorquer boards (e.g. ISIS iMTQ, 0.2 A·m² per axis).

epoch: 2020-06-01T00:00:00Z
duration_s: 21600                # 6 h: detumbling takes a few orbits at 0.2 A·m²
step_s: 0.5

orbit:
  altitude_km: 450               # (chosen) a typical ISS-deployment altitude band
  inclination_deg: 51.6          # ISS deployment orbit
  raan_deg: 0
  arg_latitude_deg: 0

spacecraft:
  inertia_kgm2: [0.0419, 0.0419, 0.0067]
  initial_attitude_deg: [0, 0, 0]
  initial_rate_deg_s: [10, -10, 10]     # about 10 °/s per axis (w_BO_B)
  initial_wheel_momentum_Nms: 0

controller:
  # (chosen) the paper's PD gains scaled by the inertia ratio 0.0419/40 ≈ 1e-3 (same time constants).
  roll:  {P: 1.0e-6, D_s: 2000, N_rad_s: 1}
  pitch: {P: 1.5e-6, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 1.5e-6, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
  derivative_on: measurement

commands:
  - {time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}   # hold the orbital frame once detumbled

modes:
  # Detumbled: |w_BI_B| below 0.5 °/s for 5 min (a detumbled body turns at ≈ 2n = 0.13 °/s).
  - {name: detumble, law: bdot, exit: {rate_below_deg_s: 0.5, for_s: 300, frame: inertial}}
  - {name: hold, law: pd}

bdot:
  variant: normalized
  gain: avanzini_giulietti

actuators:
  rods: {max_dipole_Am2: 0.2}
  wheel: {max_torque_Nm: 0.001, max_momentum_Nms: 0.01}   # (chosen) a CubeSat-class wheel

allocation:
  method: eq24
  singular_fraction: 1.0e-3

disturbances:
  gravity_gradient: true
  residual_dipole_Am2: [0, 0, 0]

field:
  truth: {model: IGRF13, kind: reference}

loops:
  - {name: dipole, actuation: allocation, model: {model: IGRF13, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF13, kind: reference}}

output:
  log_interval_s: 10
  log_digits: 9

metrics:
  settling_band_deg: 1.0
  convergence_tolerance_deg: 5.0
