#pragma once
/// TRIAD (Black 1964; Shuster & Oh 1981, "Three-axis attitude determination from vector
/// observations", J. Guidance Control 4(1), the TRIAD algorithm and its covariance). From two
/// observations, the first taken as the more accurate (TRIAD follows it exactly):
///   t1 = b1,  t2 = b1 × b2 / |b1 × b2|,  t3 = t1 × t2   (and the same triad from r1, r2),
///   R_BI = [t1_b t2_b t3_b] [t1_r t2_r t3_r]ᵀ.
/// Covariance of δθ (estimation/vector_observation.hpp) to first order in the noise, with
/// c = b1·b2, s = |b1 × b2|:
///   P = σ1² I + [ (σ2² − σ1²) b1 b1ᵀ + σ1² c (b1 b2ᵀ + b2 b1ᵀ) ] / s²
/// (about b1 the variance is (σ2² + c² σ1²)/s², across it σ1²; derived again in docs/estimation.md).
/// Degenerate pairs (|b1 × b2| or |r1 × r2| below kTriadMinSinAngle, or a zero vector) give
/// valid = false and the identity, never NaN. Exact vectors from a rotation return it to 1e-15
/// (tests/estimation/triad_test.cpp). Never throws; no allocation.
#include "estimation/vector_observation.hpp"

namespace magsim {

/// sin of the smallest angle between the two vectors (body and reference) TRIAD accepts: 1e-3
/// (0.057°). Closer pairs leave the rotation about them undetermined by noise of even 1e-4 rad.
inline constexpr double kTriadMinSinAngle = 1e-3;

/// TRIAD attitude with the covariance above and the residual χ²; `first` is followed exactly.
AttitudeSolution Triad(const VectorObservation& first, const VectorObservation& second);

/// The TRIAD covariance above for unit body vectors b1, b2 (not parallel) [rad²].
Eigen::Matrix3d TriadCovariance(const Eigen::Vector3d& b1, double sigma1_rad, const Eigen::Vector3d& b2,
                                double sigma2_rad);

}  // namespace magsim
