# Accuracy against evaluation cost for degrees 1…13 (both papers' trade-off): intensity error on a
# 500 km, 60° orbit over 15 orbits (about one day) against the full IGRF-14, and ns per evaluation.
study: degree_cost
model: IGRF14
epoch: 2025-01-01T00:00:00Z
altitude_km: 500
inclination_deg: 60
raan_deg: 0
orbits: 15
step_s: 10
timing_repeats: 5
degree: {from: 1, to: 13, step: 1}
