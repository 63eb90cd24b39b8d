# On-board attitude determination in the loop: the paper's maneuver (configs/paper_maneuver.yaml)
# flown by three loops whose flight software KNOWS NOT its attitude but determines it with a
# multiplicative EKF (gyro-driven; magnetometer and coarse-sun-sensor updates). The references are each
# loop's own on-board field model (the dipole loop determines its attitude with the dipole, the igrf
# loop with IGRF-12 = the truth, the ideal loop with the truth field) and the solar ephemeris. One
# orbit with an eclipse (the node near local noon). Run by CTest (tests/sim/engine/determination_loop_test.cpp).

epoch: 2016-01-01T00:00:00Z
duration_s: 5700                 # one orbit (94.6 min at 500 km)
step_s: 1

orbit:
  altitude_km: 500
  sun_synchronous: true
  # (chosen) The Sun's right ascension on 2016-01-01 is ≈ 281°: with the node there the orbit is a
  # noon–midnight one and passes ≈ 35 min of each orbit in the Earth's shadow.
  raan_deg: 281
  arg_latitude_deg: 0
  j2_raan_drift: true

environment:
  shadow: conical

spacecraft:
  inertia_kgm2: [30, 40, 20]     # paper: I_x = 30, I_y = 40, I_z = 20 kg·m² (principal axes)
  initial_attitude_deg: [0, 0, 0]  # roll, pitch, yaw of B relative to O
  initial_rate_deg_s: [0, 0, 0]    # w_BO_B: rotating with the orbital frame

controller:
  # Paper: (P, D, N) = (0.001, 2000, 1) "for X" and (0.0015, 1100, 1) "for Y"; the commands are roll
  # and yaw, so the second set is used for both pitch and yaw (docs/conventions.md).
  roll:  {P: 0.001,  D_s: 2000, N_rad_s: 1}
  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}
  control_period_s: 1
  # The paper's C(s) = P[1 + D N s/(s + N)] acts on the error, as a Simulink transfer-function block
  # starting from rest: the step command gives a derivative kick P·D·N·Δangle (0.17 N·m on roll) that
  # decays in 1/N = 1 s. Its angular impulse P·D·Δangle dominates the effort integrals, which is why
  # the paper's Fig. 16 curves level off. `measurement` removes the kick.
  derivative_on: error

commands:
  - {time_s: 0, roll_deg: 5, pitch_deg: 0, yaw_deg: -3}   # paper: φ = 5°, ψ = −3°

actuators:
  rods:
    # (chosen) no limit, like the paper's Eq. 24 allocation; try --set actuators.rods.max_dipole_Am2=30
    max_dipole_Am2: .inf
  wheel: {max_torque_Nm: .inf, max_momentum_Nms: .inf}

allocation:
  method: eq24                   # paper Eq. 24
  singular_fraction: 1.0e-3      # |B_y| < 0.1 % of |B| counts as near-singular (and is clamped there)

disturbances:
  gravity_gradient: false        # the paper's maneuver has no disturbances
  residual_dipole_Am2: [0, 0, 0]

field:
  truth: {model: IGRF12, kind: reference}   # degree 13, the paper's reference model

sensors:
  magnetometer: {noise_nT: 100}
  # A MEMS-class gyro (chosen): 0.15 °/√h angle random walk, 2 °/h^1.5 rate random walk, a few °/h of
  # initial bias per axis; sampled at the control period.
  gyro: {arw_deg_per_sqrt_h: 0.15, rrw_deg_per_h_1p5: 2, initial_bias_deg_h: [10, -5, 3]}
  # Coarse cosine heads on the six faces (the default) with a 90° field of view, 0.5 % of full scale
  # noise, heads below 2 % unused (> 3σ of noise); at least three heads must see the Sun, so the
  # reading drops out when the Sun lies within ~1° of a face's plane, and in eclipse. Earth albedo is
  # not modelled.
  sun_sensor: {type: coarse, fov_deg: 90, noise_fraction: 0.005, detection_threshold: 0.02}
  attitude:
    estimator: mekf
    magnetometer_sigma_deg: from_noise   # 100 nT / |B| at each sample
    sun_sensor_sigma_deg: 1              # the coarse heads' direction error (consistent NEES with 1°)
    gyro_arw_deg_per_sqrt_h: 0.15        # the filter's gyro model = the gyro above
    gyro_rrw_deg_per_h_1p5: 2
    initial_bias_sigma_deg_h: 20
    initial_attitude_sigma_deg: 5

loops:
  - {name: ideal, actuation: ideal}
  - {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}

output:
  log_interval_s: 10
  log_digits: 9                  # significant digits in the CSV (17 = lossless, ~3x slower to write)

metrics:
  settling_band_deg: 0.1         # settling time: last exit from |error| ≤ 0.1° on every axis
  convergence_tolerance_deg: 1.0 # "converged": every final error within 1°
