# Paper Figs. 13-14 and Table 4 (Navabi & Barati 2017): error index (Eq. 23) of the small-angle
# rotation against the exact one, equal roll = pitch = yaw = α, along one equatorial 500 km orbit.
study: linear_vs_nonlinear
model: IGRF12
epoch: 2016-01-01T00:00:00Z     # (chosen) as the other studies
altitude_km: 500
inclination_deg: 0              # paper: equatorial orbit
raan_deg: 0
samples_per_orbit: 600          # (chosen) the paper does not give its step count k
angle_deg: {from: 0, to: 30, step: 1}          # Fig. 14 / Table 4 angles
trace_angle_deg: {from: 10, to: 30, step: 10}  # Fig. 13 curves
