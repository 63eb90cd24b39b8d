# A 60 kg microsatellite, a 0.6 × 0.6 × 0.7 m box, holding nadir with two torque rods and a y wheel
# (the paper's allocation, eq24) under every environment torque magsim models: gravity gradient, a
# residual dipole, drag on the box with its centre of mass 5 cm off the geometric centre, and solar
# radiation pressure on the same box. docs/environment.md "Which disturbance dominates where" quotes
# the per-source RMS of this file at 400, 500 and 600 km (--set orbit.altitude_km=…). Values not
# from a data sheet are marked "(chosen)".

epoch: 2016-01-01T00:00:00Z
duration_s: 6000                 # (chosen) a little more than one orbit at 400–600 km
step_s: 0.5

orbit:
  altitude_km: 500
  sun_synchronous: true
  raan_deg: 0                    # (chosen) as configs/paper_maneuver.yaml (near dawn–dusk on this date: no eclipse)
  arg_latitude_deg: 0
  j2_raan_drift: true

spacecraft:
  # 60 kg in a 0.6 × 0.6 × 0.7 m box: I = m (a² + b²) / 12 about each axis [kg·m²]; the 0.7 m axis along z (nadir).
  inertia_kgm2: [4.25, 4.25, 3.6]
  initial_attitude_deg: [0, 0, 0]
  initial_rate_deg_s: [0, 0, 0]
  box:
    dimensions_m: [0.6, 0.6, 0.7]
    com_offset_B_m: [0.0, 0.0, 0.05]    # (chosen) 5 cm along z: propulsion and batteries low in the body
    cd: 2.2                             # flat plate in free molecular flow
    specular: 0.1                       # (chosen) mostly absorbing (solar cells, blankets)
    diffuse: 0.2

controller:
  # (chosen) the paper's PD scaled to this inertia: the same natural frequency sqrt(P/J) and damping.
  roll:  {P: 1.4e-4, D_s: 2000, N_rad_s: 1}
  pitch: {P: 1.4e-4, D_s: 2000, N_rad_s: 1}
  yaw:   {P: 1.2e-4, D_s: 2000, N_rad_s: 1}
  control_period_s: 0.5
  derivative_on: measurement

commands:
  - {time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}   # nadir

actuators:
  rods:
    max_dipole_Am2: .inf         # (chosen) unlimited, as the paper's Eq. 24
  wheel: {max_torque_Nm: .inf, max_momentum_Nms: .inf}

allocation:
  method: eq24
  singular_fraction: 1.0e-3

disturbances:
  gravity_gradient: true
  residual_dipole_Am2: [0.0, 0.0, 0.05]     # (chosen) ~0.05 A·m², typical of an uncompensated microsatellite
  aerodynamic: true
  solar_radiation: true

environment:
  shadow: conical
  atmosphere: exponential        # Vallado Table 8-4 (static; no solar cycle)

field:
  truth: {model: IGRF12, kind: reference}

loops:
  - {name: ideal, actuation: ideal}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}

output:
  log_interval_s: 10
  log_digits: 9
