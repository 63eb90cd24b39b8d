# Monte Carlo of configs/cubesat_detumble.yaml: a 3U CubeSat detumbling from dispersed
# initial rates, orbits and epochs, then acquiring and holding nadir. summary.json reports, per
# loop, the detumble-time percentiles, the fraction of runs that never detumbled, and the
# acquisition: the fraction that never settled within metrics.convergence_tolerance_deg (5°) by
# the end of the 48 h run and the settle-time percentiles.
base: cubesat_detumble.yaml        # the `magsim run` scenario, relative to this file
runs: 200
seed: 20261216

set:
  # 48 h: detumbling alone takes 3 h (median) to 5 h (max), and the weak rods need up to two days to
  # bring a large attitude error in: 28 of the 200 igrf loops settle only after 24 h.
  - "duration_s=172800"
  # After B-dot, the large-angle quaternion law instead of the base's small-angle PD, which starts
  # from whatever attitude detumbling left (measured over the former 6 h, without unloading: 40 % of
  # the igrf loops settled with the PD, 61 % with the quaternion law and these gains).
  - "modes=[{name: detumble, law: bdot, exit: {rate_below_deg_s: 0.5, for_s: 300, frame: inertial}}, {name: hold, law: quaternion_pd}]"
  # (chosen) K = kJ, C = cJ scaled to the 0.2 A·m² rods: ω_n = √(k/2) = 3.2e-3 rad/s (a 2000 s
  # period), ζ = c/√(2k) = 0.71. At a 90° error the demand is kJ·0.71 ≈ 6e-7 N·m, a tenth of the
  # rods' ~6e-6 N·m, leaving room for the rate term and for the part along B the rods cannot make.
  # With the microsatellite defaults (k = 2e-4, ω_n = 0.01 rad/s) 91 % of the igrf loops settled in
  # 24 h against 94.5 % with these (no unloading, 200 runs, epochs to the end of 2024).
  - "quaternion_pd={gains: inertia_scaled, k_1_s2: 2.0e-5, c_1_s: 0.0045, gyroscopic_compensation: false, target: orbital}"
  # The flight software scales the dipole into the rod limits and the wheel closes y against the
  # limited rods (allocation.limit_rods).
  - "allocation.limit_rods=true"
  # (chosen) Unloading while holding: the wheel's 0.01 N·m·s fills with the y torque the rods make
  # alongside (Eq. 24 gives it to the wheel), and a saturated wheel was the commonest failure.
  # Measured in this campaign: without unloading 96.5 % of the igrf loops settled in 48 h (93.7 % of
  # 1000 runs drawn with epochs to the end of 2024), with k_u = 3e-5 /s 96 %, with 1e-4 /s 99.5 %
  # (and 99.5 % of 1000 runs). The dumping dipole is computed from each loop's own field model, so
  # the dipole loop dumps in a wrong direction and pays for it: 82.5 % settled, median 31 h
  # (88.5 % without unloading).
  - "unloading={gain_per_s: 1.0e-4, target_momentum_Nms: 0}"

dispersions:
  - {key: spacecraft.initial_rate_deg_s, uniform: {min: -12, max: 12, size: 3}}   # about 10 °/s per axis
  - {key: orbit.inclination_deg, uniform: {min: 40, max: 98}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2020-01-01, to: 2024-12-29}}               # the 48 h run ends within IGRF-13 (to 2025.0)
  - {key: spacecraft.inertia_scale, normal: {mean: 1, std: 0.05, min: 0.8, max: 1.2}}
