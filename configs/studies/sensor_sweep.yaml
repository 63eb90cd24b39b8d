# Model or magnetometer? The paper maneuver with three allocation loops side by side: the
# scenario's dipole model and IGRF model (both rotated into body axes with the estimated attitude)
# and `mag`, which allocates with the magnetometer reading. One sensor error is swept at a time, the
# others ideal; every value is flown with `seeds` noise seeds (the scenario's `seed:`).
study: sensor_sweep
scenario: configs/paper_maneuver.yaml   # a `magsim run` scenario with loops named dipole and igrf
duration_s: 0                           # 0 = the scenario's own (12 000 s)
orbits:
  - {name: paper}                       # no inclination_deg: the scenario's orbit (sun-synchronous, 97.40°)
  - {name: i45, inclination_deg: 45}    # the scenario's orbit, not sun-synchronous, at 45°
# The issue's values (the defaults when a key is absent) plus a few more that bracket where the mag
# loop's penalty crosses the dipole loop's: 3000 and 10 000 nT, 3°, 7.5° and 10°, 0.01, 0.02 and 0.2°.
noise_nT: [0, 10, 30, 100, 300, 1000, 3000, 10000]    # magnetometer white noise, 1σ per axis (mag loop only)
misalignment_deg: [0, 0.5, 1, 2, 3, 5, 7.5, 10]       # magnetometer 3-2-1 misalignment (mag loop only) ...
misalignment_pattern: [1, 1, 1]                       # ... = angle × pattern on (x, y, z): the same angle on all three axes
attitude_noise_deg: [0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1]  # attitude knowledge, 1σ per Euler angle (all three loops)
seeds: 16                               # seeds first_seed … first_seed + seeds − 1 per value (default 8)
first_seed: 1
