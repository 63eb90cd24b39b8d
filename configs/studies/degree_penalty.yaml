# The closed-loop penalty against the on-board field degree (docs/studies.md, `degree_penalty`):
# the paper maneuver flown with one allocation loop per on-board model — the simplified dipole
# (paper Eq. 15), the centered dipole, degrees 1 … 13 of IGRF-12 (degree 1 is the paper's tilted
# "dipole") and the truth itself (`reference`, degree 13) — over 7 inclinations × 4 RAANs × 4 start
# points × 2 epochs = 224 runs of 12 000 s, 16 loops each (≈ 75 s of CPU: under a minute on 2 idle
# cores, 2–3 min on a loaded machine).
study: degree_penalty
scenario: configs/paper_maneuver.yaml
# Within IGRF-12's validity window (2015.0–2020.0); the Earth's rotation phase and the field's
# secular change differ between them.
epochs: [2016-01-01T00:00:00Z, 2018-07-01T00:00:00Z]
# 97.4° ≈ the paper's sun-synchronous 500 km orbit (97.40°); the others are plain circular orbits.
inclination_deg: [0, 30, 45, 60, 75, 90, 97.4]
raan_deg: [0, 90, 180, 270]
# Where in the orbit the maneuver starts: the derivative kick of the first seconds dominates the
# effort integrals (configs/paper_maneuver.yaml), so the field at the start point weighs most.
arg_latitude_deg: [0, 90, 180, 270]
seeds: 1                 # the paper maneuver has ideal sensors: a second seed would repeat the first
degrees: {from: 1, to: 13, step: 1}
named_models: [simplified_dipole, centered_dipole]
