# Monte Carlo of configs/cubesat_detumble.yaml: a 3U CubeSat detumbling from dispersed
# initial rates, orbits and epochs. summary.json reports, per loop, the detumble-time percentiles
# and the fraction of runs that never detumbled within the 6 h run.
base: cubesat_detumble.yaml        # the `magsim run` scenario, relative to this file
runs: 200
seed: 20261216

dispersions:
  - {key: spacecraft.initial_rate_deg_s, uniform: {min: -12, max: 12, size: 3}}   # about 10 °/s per axis
  - {key: orbit.inclination_deg, uniform: {min: 40, max: 98}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2020-01-01, to: 2024-12-31}}               # within IGRF-13's window
  - {key: spacecraft.inertia_scale, normal: {mean: 1, std: 0.05, min: 0.8, max: 1.2}}
