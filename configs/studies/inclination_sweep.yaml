# Paper Fig. 7 and Table 3 (Navabi & Barati 2017): mean and maximum relative intensity error of each
# model against the reference over 30 orbits at 500 km, inclination 0…180° in 10° steps.
study: inclination_sweep
model: IGRF12                   # the paper's coefficient generation (degree 13 = reference)
epoch: 2016-01-01T00:00:00Z     # (chosen) the paper shifts its coefficients to 2016 (Table 1)
altitude_km: 500
orbits: 30                      # paper: "30 orbital periods"
step_s: 10                      # (chosen) 10 s samples: 568 per orbit
raan_deg: 0                     # (chosen) the paper gives no node; 0 = vernal equinox at the epoch
inclination_deg: {from: 0, to: 180, step: 10}
