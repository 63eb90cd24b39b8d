# Detumble, then point: the paper spacecraft (Navabi & Barati 2017, Section 4.5) leaves its
# launcher tumbling at a few °/s; B-dot with the Avanzini–Giulietti gain brings it to rest, then the
# large-angle quaternion law (control/laws/quaternion_pd.hpp) turns it from wherever detumbling left
# it to roll 5° / yaw −3° and holds it there, with slow wheel-momentum unloading. Every loop flies the
# sequence on its own. Values the paper does not give are marked "(chosen)".
# Measured (docs/flight_modes.md): every loop detumbles in 3930 s; the igrf (full-model) and mag loops
# then settle within 1° at 80 338.5 s (14.2 orbits of 5677 s; within 2° from 30 800 s, 5.4 orbits) and
# are within 1° for 98 % of the run.

epoch: 2016-01-01T00:00:00Z
# (chosen) 24 h: detumbling takes about one to three orbits with 30 A·m² rods, the PD maneuver
# (time constant ≈ 2000 s) and the unloading (≈ 1/k_u) need hours more.
duration_s: 86400
step_s: 0.5

orbit:
  altitude_km: 500               # paper: 500 km sun-synchronous
  sun_synchronous: true
  raan_deg: 0                    # (chosen) as configs/paper_maneuver.yaml
  arg_latitude_deg: 0
  j2_raan_drift: true

spacecraft:
  inertia_kgm2: [30, 40, 20]     # paper: principal moments [kg·m²]
  initial_attitude_deg: [20, -10, 30]   # (chosen) anywhere: B-dot does not need the attitude
  initial_rate_deg_s: [2, -3, 1.5]      # (chosen) a few °/s after separation (w_BO_B)
  initial_wheel_momentum_Nms: 0         # the wheel is still at separation

controller:
  roll:  {P: 0.001,  D_s: 2000, N_rad_s: 1}   # paper's gains, as configs/paper_maneuver.yaml
  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
  # (chosen) on the measurement: entering the pointing mode after detumbling gives no derivative kick.
  derivative_on: measurement

commands:
  # paper: φ = 5°, ψ = −3°: the quaternion law's target is the orbital frame turned by this command
  - {time_s: 0, roll_deg: 5, pitch_deg: 0, yaw_deg: -3}

modes:
  # B-dot until |w_BI_B| has stayed below 0.3 °/s for 10 min. A detumbled body follows the field's
  # rotation at |w_BI| ≈ 2n = 0.13 °/s (docs/conventions.md), so the threshold sits above that.
  # At most 12 h of B-dot, then pointing is tried anyway.
  - {name: detumble, law: bdot, exit: {rate_below_deg_s: 0.3, for_s: 600, frame: inertial}, max_duration_s: 43200}
  # The paper's small-angle PD (law: pd) never converges from the attitude detumbling leaves (a
  # 3-2-1 error of tens of degrees): the quaternion law's error is the eigen-axis rotation, valid at
  # any angle.
  - {name: point, law: quaternion_pd}

quaternion_pd:
  gains: inertia_scaled          # K = k J, C = c J
  k_1_s2: 2.0e-4                 # (chosen) ω_n = √(k/2) = 0.01 rad/s: a 630 s period, slow against the rods' authority
  c_1_s: 0.014                   # (chosen) ζ = c/√(2k) = 0.7
  # (chosen) off: compensating ω × (Jω + h_w ŷ) spends rod torque on the wheel's gyroscopic term
  # (measured with it on: igrf 96 % of the time within 1° instead of 98 %, settled 36 s earlier).
  gyroscopic_compensation: false
  target: orbital                # O turned by the active command

bdot:
  variant: normalized            # Avanzini & Giulietti, J. Guid. Control Dyn. 35(4), 2012
  gain: avanzini_giulietti       # k* = 2 n (1 + sin ξ_m) J_min, resolved and printed at the start

# (chosen) cross_product, slow: at k_u = 1e-3 its dumping torque k_u Δh (≈ 6e-4 N·m at 0.6 N·m·s) is as
# large as what 30 A·m² rods make (≈ 9e-4 N·m) and the pointing never settles; at 1e-4 (a 2.8 h time
# constant) the igrf loop's wheel stays within ±2 N·m·s.
unloading:
  gain_per_s: 1.0e-4
  target_momentum_Nms: 0         # (chosen) no momentum bias

actuators:
  rods:
    # (chosen) 30 A·m² per rod: the class of torque rods flown on 50–150 kg satellites (for
    # example ZARM's MT30 series); a spacecraft of 30–40 kg·m² needs tens of A·m² to detumble in hours.
    # Rods on x, y and z: B-dot uses all three; the pointing law's Eq. 24 uses x and z (the y rod
    # stays idle while pointing) and the unloading dipole lies in the x–z plane.
    axes: [x, y, z]
    max_dipole_Am2: 30
  # (chosen) a small momentum wheel: 20 mN·m, 4 N·m·s.
  wheel: {max_torque_Nm: 0.02, max_momentum_Nms: 4}

allocation:
  method: eq24
  singular_fraction: 1.0e-3
  # The flight software limits the dipole to the rods' 30 A·m² itself and the wheel closes y against
  # the limited rods. Without it, on the passes where B_y is small Eq. 24's wheel torque cancels a
  # rod y torque the saturated rods never make, and pitch is thrown 7° off (measured at 79 400 s).
  limit_rods: true

disturbances:
  gravity_gradient: true         # (chosen) on: the unloading has momentum to remove
  residual_dipole_Am2: [0.1, 0.1, 0.1]   # (chosen) a typical small residual dipole

field:
  truth: {model: IGRF12, kind: reference}

# Every loop's B-dot reads its magnetometer (ideal here: no sensors section); mag also allocates
# with the reading instead of a model.
loops:
  - {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}
  - {name: mag, actuation: allocation, field: magnetometer}

output:
  log_interval_s: 10
  log_digits: 9

metrics:
  settling_band_deg: 0.1
  convergence_tolerance_deg: 1.0
