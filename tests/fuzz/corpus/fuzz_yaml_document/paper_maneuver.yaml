# The attitude maneuver of Navabi & Barati (2017), Section 4.5: roll 5°, yaw −3° with two torque rods
# (x, z) and a y reaction wheel, flown by three loops at once: ideal torque, allocation with the
# dipole model, allocation with the IGRF reference. Values the paper does not give are chosen here
# and marked "(chosen)".

# (chosen) 2016.0: the paper shifts its IGRF-12 coefficients to 2016 (Table 1, "2016 Normalized").
epoch: 2016-01-01T00:00:00Z
# (chosen) 12 000 s: the slow PD design (time constant P/(P·D) ≈ 2000 s) settles within it.
duration_s: 12000
# Fixed RK4 step; the controller samples at the same 0.5 s (control_period_s below). The dipole
# loop's efforts depend on this period (README, "Step-size convergence").
step_s: 0.5

orbit:
  altitude_km: 500               # paper: "a circular sun-synchronous orbit of 500 km"
  sun_synchronous: true          # inclination from J2: 97.40° at 500 km
  # (chosen) The paper gives no RAAN; 0° (node on the vernal-equinox direction) is the neutral value.
  # The penalty depends strongly on it (README, "How the penalty varies"): at 78.5° (a 10:30
  # descending-node orbit on this date) the dipole loop diverges.
  raan_deg: 0
  arg_latitude_deg: 0            # (chosen) start at the ascending node
  j2_raan_drift: true            # a sun-synchronous orbit precesses by definition

spacecraft:
  inertia_kgm2: [30, 40, 20]     # paper: I_x = 30, I_y = 40, I_z = 20 kg·m² (principal axes)
  initial_attitude_deg: [0, 0, 0]  # roll, pitch, yaw of B relative to O
  initial_rate_deg_s: [0, 0, 0]    # w_BO_B: rotating with the orbital frame

controller:
  # Paper: (P, D, N) = (0.001, 2000, 1) "for X" and (0.0015, 1100, 1) "for Y"; the commands are roll
  # and yaw, so the second set is used for both pitch and yaw (docs/CONVENTIONS.md).
  roll:  {P: 0.001,  D_s: 2000, N_rad_s: 1}
  pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}
  yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}
  control_period_s: 0.5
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

loops:
  - {name: ideal, actuation: ideal}
  - {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}
  - {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}

output:
  log_interval_s: 1              # one CSV row per loop per second
  log_digits: 9                  # significant digits in the CSV (17 = lossless, ~3x slower to write)

metrics:
  settling_band_deg: 0.1         # settling time: last exit from |error| ≤ 0.1° on every axis
  convergence_tolerance_deg: 1.0 # "converged": every final error within 1°
