# Paper Figs. 2, 3 and 5 (Navabi & Barati 2017): orbital-frame components, intensity and relative
# intensity error of every model over one orbit at 500 km, for inclinations 0°, 60° and 90°.
study: models_along_orbit
model: IGRF12
epoch: 2016-01-01T00:00:00Z     # (chosen) as the other studies; the paper gives no date
altitude_km: 500
raan_deg: 0                     # (chosen) the paper gives no node
orbits: 1
step_s: 20                      # (chosen) 20 s samples: 285 per orbit (keeps each CSV < 300 KB)
orbits_inclination:
  - {inclination_deg: 0}
  - {inclination_deg: 60}       # Figs. 2-3
  - {inclination_deg: 90}
