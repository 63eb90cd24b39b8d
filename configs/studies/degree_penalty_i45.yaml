# `degree_penalty` at 45° only, on a finer and wider population than configs/studies/degree_penalty.yaml:
# IGRF-14 as the truth (degrees 1 … 13 of it on board), epochs from 2015.5 to 2023.0, 8 RAANs × 8
# start points: 192 runs of the paper maneuver (≈ 55 s of CPU). It is the population of a Monte Carlo
# grid like configs/mc_orbits.yaml (RAAN, start phase and a decade of epochs dispersed, IGRF-14),
# sampled on a lattice, so that its interquartile ranges can be set beside those of a cruder
# Monte Carlo version (results/REPORT.md §15).
study: degree_penalty
scenario: configs/paper_maneuver.yaml
model: IGRF14            # truth and on-board coefficients (the scenario's IGRF-12 ends at 2020)
epochs: [2015-07-01T00:00:00Z, 2019-04-01T00:00:00Z, 2023-01-01T00:00:00Z]
inclination_deg: [45]
raan_deg: [0, 45, 90, 135, 180, 225, 270, 315]
arg_latitude_deg: [0, 45, 90, 135, 180, 225, 270, 315]
seeds: 1
degrees: {from: 1, to: 13, step: 1}
named_models: [simplified_dipole, centered_dipole]
