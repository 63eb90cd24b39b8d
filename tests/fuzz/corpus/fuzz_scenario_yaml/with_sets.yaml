epoch: 2016-01-01T00:00:00Z
duration_s: 12000
step_s: 0.5
orbit:
  altitude_km: 500
  sun_synchronous: true
  raan_deg: 0
  arg_latitude_deg: 0
  j2_raan_drift: true
spacecraft:
  inertia_kgm2: [30, 40, 20]
  initial_attitude_deg: [0, 0, 0]
  initial_rate_deg_s: [0, 0, 0]
controller:
  roll:  {P: 0.001,  D_s: 2000, N_rad_s: 1}
  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
  derivative_on: error
commands:
  - {time_s: 0, roll_deg: 5, pitch_deg: 0, yaw_deg: -3}
actuators:
  rods:
    max_dipole_Am2: .inf
  wheel: {max_torque_Nm: .inf, max_momentum_Nms: .inf}
allocation:
  method: eq24
  singular_fraction: 1.0e-3
disturbances:
  gravity_gradient: false
  residual_dipole_Am2: [0, 0, 0]
field:
  truth: {model: IGRF12, kind: reference}
loops:
  - {name: ideal, actuation: ideal}
  - {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}
output:
  log_interval_s: 1
  log_digits: 9
metrics:
  settling_band_deg: 0.1
  convergence_tolerance_deg: 1.0
#--set
orbit.sun_synchronous=false
orbit.inclination_deg=60
actuators.rods.max_dipole_Am2=30
controller.control_period_s=1
output.log_interval_s=10
