# Monte Carlo over orbits of the paper's Section 4.5 maneuver (roll 5°, yaw −3°, 12 000 s at 0.5 s
# steps, loops ideal / dipole / igrf): how much extra effort does the dipole model cost across
# RAAN, orbit phase, epoch and inclination, next to the paper's single "about 15 %"?
# Results: results/mc_orbits/ (scripts/plot_mc.py); docs/montecarlo.md explains every key.
base: paper_maneuver.yaml          # the `magsim run` scenario, relative to this file
runs: 2000                         # 400 per inclination (the grid below has 5 cells)
seed: 20250601                     # master seed: run i draws from a hash of (seed, i) only

set:                               # applied to every run, exactly like `magsim run --set`
  # IGRF-14 is the truth and the igrf loop's model; the dipole loop uses IGRF-14's own n = 1 terms.
  # (IGRF-14 covers the 2015-2025 epochs; the base's IGRF-12 would end at 2020.)
  - "field.truth={model: IGRF14, kind: reference}"
  - "loops=[{name: ideal, actuation: ideal}, {name: dipole, actuation: allocation, model: {model: IGRF14, kind: dipole}}, {name: igrf, actuation: allocation, model: {model: IGRF14, kind: reference}}]"

dispersions:
  # Full-factorial grid: run i flies inclination cell i mod 5, so every inclination gets exactly
  # runs/5 runs and any shard split keeps the balance.
  - name: inclination
    grid:
      - {label: sso, set: {orbit.sun_synchronous: true}}          # 97.40° at 500 km (J2)
      - {label: i75, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 75}}
      - {label: i60, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 60}}
      - {label: i45, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 45}}
      - {label: i30, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 30}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}            # node anywhere
  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}    # maneuver starts anywhere in the orbit
  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2025-01-01}} # a decade of secular variation
