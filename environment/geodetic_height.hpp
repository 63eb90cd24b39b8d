#pragma once
/// Height above the WGS-84 ellipsoid of a point given in E or in I (the two differ by a rotation
/// about z, which changes neither |z| nor the distance from the axis, hence not the height), by
/// Heikkinen's closed form (M. Heikkinen, "Geschlossene Formeln zur Berechnung räumlicher
/// geodätischer Koordinaten aus rechtwinkligen Koordinaten", Z. Vermess. 107, 1982; as written in
/// J. Zhu, "Conversion of Earth-centered Earth-fixed coordinates to geodetic coordinates",
/// IEEE Trans. AES 30(3), 1994): with p = √(x² + y²), e² and b of WGS-84,
///   F = 54 b² z²,  G = p² + (1 − e²) z² − e² (a² − b²),  c = e⁴ F p² / G³,
///   s = ∛(1 + c + √(c² + 2c)),  P = F / (3 (s + 1/s + 1)² G²),  Q = √(1 + 2 e⁴ P),
///   r₀ = −P e² p / (1 + Q) + √(a²/2 (1 + 1/Q) − P (1 − e²) z² / (Q (1 + Q)) − P p²/2),
///   U = √((p − e² r₀)² + z²),  V = √((p − e² r₀)² + (1 − e²) z²),  h = U (1 − b² / (a V)).
/// No iteration and no trigonometry (one cube root, five square roots): the atmosphere models call
/// it every step. Agrees with GeographicLib's exact conversion to 2.3e-8 m from 0 to 40 000 km
/// height at all latitudes (test).
/// Precondition: |r| ≥ 1000 km (the closed form degenerates near the centre). Never throws.
#include <Eigen/Core>

namespace magsim {

double GeodeticHeight_m(const Eigen::Vector3d& r_m);

}  // namespace magsim
