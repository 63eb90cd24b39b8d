base: base.yaml
runs: 20
seed: 20250601
set:
  - "output.log_interval_s=0"
dispersions:
  - name: inclination
    grid:
      - {label: i75, set: {orbit.inclination_deg: 75}}
      - {label: i45, set: {orbit.inclination_deg: 45}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2019-01-01}}
  - {key: spacecraft.inertia_scale, normal: {mean: 1, std: 0.05, min: 0.8, max: 1.2}}
  - {key: spacecraft.initial_attitude_deg, normal: {mean: 0, std: 1, size: 3}}
  - {key: spacecraft.initial_rate_deg_s, uniform: {min: -0.01, max: 0.01, size: 3}}
  - {key: allocation.method, choice: [eq24, least_squares]}
