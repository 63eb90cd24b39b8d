# Monte Carlo over real satellites: the paper's Section 4.5 maneuver flown on each satellite of a
# TLE catalogue (SGP4), started at random times of a day, with the random initial attitude of a
# loosely pointed spacecraft. configs/leo_sample.tle holds three low-Earth-orbit element sets of the
# official SGP4 verification set (Vallado et al., AIAA 2006-6753, file SGP4-VER.TLE): catalogue
# 06251 (DELTA 1 DEB, 58°, perigee 377 km), 28057 (CBERS 2, sun-synchronous, e = 8.8e-5) and 29238
# (SL-12 DEB, 51.6°, e = 0.02, perigee 212 km). Their epochs are 2006-06-25/26, so the runs start
# on 2006-06-27 and SGP4 propagates at most ~1.5 days from each epoch.
base: paper_maneuver.yaml
runs: 300
seed: 20261216

set:
  - "orbit={type: tle, tle_file: leo_sample.tle, tle_name: CBERS 2}"   # relative to the base file
  - "field.truth={model: IGRF12, kind: reference}"

dispersions:
  # Every satellite of the file as a full-factorial grid: each gets runs/3 runs whatever the shard
  # split (without `grid: true` a satellite is drawn at random per run).
  - {name: satellite, tle_catalog: {file: leo_sample.tle, grid: true}}
  - {key: epoch, date_uniform: {from: 2006-06-27T00:00:00Z, to: 2006-06-27T20:00:00Z}}   # anywhere in the orbit
  - {key: spacecraft.initial_attitude_deg, normal: {mean: 0, std: 0.5, size: 3}}
