# Paper Figs. 10-12 (Navabi & Barati 2017): reference intensity and simplified-dipole intensity error
# on an altitude × inclination grid at 1/5, 2/5 and 4/5 of the orbital period (orbits start at the
# ascending node at the epoch).
study: altitude_inclination
model: IGRF12
epoch: 2016-01-01T00:00:00Z
raan_deg: 0
altitude_km: {from: 0, to: 2000, step: 50}
inclination_deg: {from: 0, to: 90, step: 5}
period_fractions:
  - {fraction: 0.2}
  - {fraction: 0.4}
  - {fraction: 0.8}
