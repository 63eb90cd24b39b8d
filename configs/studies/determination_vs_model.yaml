# Attitude determination and pointing against the on-board field model (docs/studies.md,
# `determination_vs_model`): configs/determination_mekf.yaml (the paper maneuver, one orbit, a
# gyro-driven MEKF whose magnetometer reference is each loop's own model) with one loop per model —
# the simplified and centered dipoles, degrees 1 … 13 of IGRF-12 and the truth (`reference`) — for
# gyro + magnetometer and gyro + magnetometer + coarse sun sensor, over 3 inclinations × 6 RAANs ×
# 2 epochs × 2 seeds: 2 × 72 = 144 runs of 5 700 s at 1 Hz, 16 loops each (about 1 min on 2 threads).
study: determination_vs_model
scenario: configs/determination_mekf.yaml
epochs: [2016-01-01T00:00:00Z, 2018-04-01T00:00:00Z]
# The RAANs move the Sun around the orbit plane: β from about −80° to +80° over the grid.
inclination_deg: [30, 60, 97.4]
raan_deg: [0, 60, 120, 180, 240, 300]
seeds: 2                 # magnetometer, gyro and sun-sensor noise streams
degrees: {from: 1, to: 13, step: 1}
named_models: [simplified_dipole, centered_dipole]
sensor_sets: [gyro_magnetometer, gyro_magnetometer_sun]
# "Which degree for which accuracy": the lowest degree whose determination (or pointing) RMS is
# within each value in at least required_fraction of the runs.
accuracy_deg: [2, 1, 0.5, 0.2, 0.1, 0.05]
required_fraction: 0.95
