# What fixes the near-polar failures? The paper maneuver at SSO, 75° and 45° for every
# allocation (eq24, least_squares, cross_product with three rods) × rod limit (unlimited, 100, 30,
# 10 A·m²), with three field sources flying side by side in every run: the dipole model, the full
# IGRF-14 model, and a magnetometer with the realistic errors of configs/mc_sensors.yaml. Every loop
# has the same realistic attitude knowledge (0.1°). RAAN, start point and epoch are random.
# 36 cells × 20 runs = 720 runs: about a minute on 2 cores.
base: paper_maneuver.yaml
runs: 720
seed: 20261216

set:
  - "field.truth={model: IGRF14, kind: reference}"
  - "loops=[{name: ideal, actuation: ideal}, {name: dipole, actuation: allocation, model: {model: IGRF14, kind: dipole}}, {name: igrf, actuation: allocation, model: {model: IGRF14, kind: reference}}, {name: mag, actuation: allocation, field: magnetometer}]"
  # Realistic sensor errors (see configs/mc_sensors.yaml for the source class).
  - "sensors.magnetometer.noise_nT=200"
  - "sensors.magnetometer.bias_nT=[300, -200, 250]"
  - "sensors.magnetometer.misalignment_deg=[0.5, -0.5, 0.5]"
  - "sensors.magnetometer.scale_factor=[0.005, -0.005, 0.005]"
  - "sensors.magnetometer.resolution_nT=73"
  - "sensors.magnetometer.range_nT=88000"
  - "sensors.attitude.noise_deg=0.1"
  - "output.log_interval_s=0"

dispersions:
  - name: inclination
    grid:
      - {label: sso, set: {orbit.sun_synchronous: true}}
      - {label: i75, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 75}}
      - {label: i45, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 45}}
  - name: allocation
    grid:
      - {label: eq24, set: {allocation.method: eq24}}
      - {label: least_squares, set: {allocation.method: least_squares}}
      - {label: cross_product_xyz, set: {allocation.method: cross_product, actuators.rods.axes: [x, y, z]}}
  - name: rod_limit
    grid:
      - {label: unlimited, set: {actuators.rods.max_dipole_Am2: .inf}}
      - {label: m100, set: {actuators.rods.max_dipole_Am2: 100}}
      - {label: m30, set: {actuators.rods.max_dipole_Am2: 30}}
      - {label: m10, set: {actuators.rods.max_dipole_Am2: 10}}
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2025-01-01}}
