# Filipski & Varatharajoo (degree-12 WMM2005 truncated to 10, 8, 6, 4 along a 540 km, 2° orbit).
# WMM2005 is not in the data set: the first case is IGRF-14 at 2005.16 truncated to degree 12 (IGRF-14
# holds the definitive DGRF-2005 coefficients), the second WMM2010 at 2010.16.
study: truncation
altitude_km: 540
inclination_deg: 2
raan_deg: 0                     # (chosen) the paper gives no node
orbits: 1                       # their Fig. 7 statistics are "for the data of one orbit"
truth_degree: 12
degree: {from: 4, to: 10, step: 2}
sampling:
  - {step_s: 50, series: true}  # the paper's step
  - {step_s: 1}                 # 1 s samples: are the 50 s statistics converged?
cases:
  - {name: igrf14_2005, model: IGRF14, epoch_decimal_year: 2005.16}
  - {name: wmm2010_2010, model: WMM2010, epoch_decimal_year: 2010.16}
