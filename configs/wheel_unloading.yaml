# Wheel unloading that converges: the paper spacecraft (Navabi & Barati 2017, Section 4.5)
# holds nadir with the paper's PD while the rods and gravity gradient bring its y wheel from
# 0.15 N·m·s to a momentum bias of 0.1 N·m·s. The pitch_offset law (control/laws/unloading.hpp) offsets the
# PD's pitch reference so that gravity gradient takes the momentum out; README "Flight modes" derives
# it. Compare with --set unloading.gain_per_s=0 (no unloading) and --set unloading.method=cross_product.
# Values the paper does not give are marked "(chosen)".

epoch: 2016-01-01T00:00:00Z
duration_s: 22708                # (chosen) 4 orbits of 5 676.98 s (500 km circular)
step_s: 0.5

orbit:
  altitude_km: 500               # paper: 500 km sun-synchronous
  sun_synchronous: true
  raan_deg: 0                    # (chosen) as configs/paper_maneuver.yaml
  arg_latitude_deg: 0
  j2_raan_drift: true

spacecraft:
  inertia_kgm2: [30, 40, 20]     # paper: principal moments [kg·m²]; lever 3n²(I_x − I_z) = 3.7e-5 N·m/rad
  initial_attitude_deg: [0, 0, 0]
  initial_rate_deg_s: [0, 0, 0]
  initial_wheel_momentum_Nms: 0.15   # (chosen) 0.05 N·m·s above the bias

controller:
  roll:  {P: 0.001,  D_s: 2000, N_rad_s: 1}   # paper's gains, as configs/paper_maneuver.yaml
  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
  derivative_on: measurement     # (chosen) the moving pitch reference gives no derivative kick

commands:
  # (chosen) nadir: holding it needs no torque, so the wheel has no drift of its own. With the paper's
  # roll 5° / yaw −3° the wheel momentum swings by ±0.15 N·m·s within each orbit (README).
  - {time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}

unloading:
  method: pitch_offset
  # (chosen) 1/k_u = 5000 s: slow against the pitch loop's slow pole (9.3e-4 rad/s, 1075 s).
  gain_per_s: 2.0e-4
  target_momentum_Nms: 0.1       # (chosen) a momentum bias, as in NASA 42's MomBiasFSW
  # max_offset_deg: 5 (the default) bounds the attitude error the law adds; at 5° it unloads at most
  # 3.2e-6 N·m (0.018 N·m·s per orbit).

actuators:
  rods:
    max_dipole_Am2: .inf         # as configs/paper_maneuver.yaml (Eq. 24 without limits)
  wheel: {max_torque_Nm: .inf, max_momentum_Nms: .inf}

allocation:
  method: eq24
  singular_fraction: 1.0e-3

disturbances:
  gravity_gradient: true         # the lever of pitch_offset
  residual_dipole_Am2: [0, 0, 0]

field:
  truth: {model: IGRF12, kind: reference}

loops:
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}

output:
  log_interval_s: 10
  log_digits: 9

metrics:
  settling_band_deg: 0.1
  convergence_tolerance_deg: 1.0
