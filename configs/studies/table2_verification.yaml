# Paper Table 2 (Navabi & Barati 2017): the degree-13 reference field against WMM at two sites,
# on the ellipsoid and 500 km above it, in geodetic North-East-Down (the WMM convention).
study: table2_verification
# The paper's "WMM results" are WMM2010 at 2014.0 (docs/conventions.md); they are the comparison.
model: WMM2010
epoch: 2014-01-01T00:00:00Z
# The paper's reference is IGRF-12 to degree 13; IGRF-14 (the current generation) is shown too.
reference_models:
  - {model: IGRF12}
  - {model: IGRF14}
# The paper names the sites but gives no coordinates: (chosen) central London, and the point where
# the equator crosses the prime meridian.
sites:
  - {name: london, latitude_deg: 51.5074, longitude_deg: -0.1278}
  - {name: lat0_lon0, latitude_deg: 0, longitude_deg: 0}
altitude_km: {from: 0, to: 500, step: 500}   # geodetic heights: 0 and 500 km
