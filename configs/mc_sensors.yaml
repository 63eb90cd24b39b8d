# The paper maneuver across orbits with realistic sensor errors: the dipole model, the
# full IGRF-14 model and a magnetometer fly side by side, all with 0.1° attitude knowledge.
#
# Sensor values: the class of low-cost AMR magnetometers flown on CubeSats (Honeywell HMC5883L-class
# data sheet figures as commonly quoted: ±0.88 G range = 88 000 nT, 0.73 mG/LSB = 73 nT resolution,
# ~2 mG = 200 nT noise), with residual errors after an on-ground calibration assumed here: a few
# hundred nT of bias, 0.5 % scale and 0.5° misalignment. The values are typical of the class, not
# transcribed from one part's data sheet; replace them with your sensor's. 0.1° attitude knowledge
# is the class of a coarse sun sensor + magnetometer solution.
base: paper_maneuver.yaml
runs: 300
seed: 20261217

set:
  - "field.truth={model: IGRF14, kind: reference}"
  - "loops=[{name: ideal, actuation: ideal}, {name: dipole, actuation: allocation, model: {model: IGRF14, kind: dipole}}, {name: igrf, actuation: allocation, model: {model: IGRF14, kind: reference}}, {name: mag, actuation: allocation, field: magnetometer}]"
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
  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}
  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}
  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2025-01-01}}
