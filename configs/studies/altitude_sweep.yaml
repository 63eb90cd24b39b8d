# Paper Figs. 8-9 (Navabi & Barati 2017): mean intensity and mean/maximum relative intensity error
# of every model against altitude. The paper does not state the orbit; (chosen) 60° as in Section 4.2,
# one orbit of 600 samples per altitude.
study: altitude_sweep
model: IGRF12
epoch: 2016-01-01T00:00:00Z
inclination_deg: 60
raan_deg: 0
orbits: 1
samples_per_orbit: 600
altitude_km: {from: 0, to: 2000, step: 50}
