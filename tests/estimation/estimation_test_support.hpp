#pragma once
// Random attitudes and noisy unit vectors for the estimation tests, drawn from core/random_stream.hpp.
#include <cmath>

#include <Eigen/Geometry>

#include "core/random_stream.hpp"

namespace magsim::test {

/// Uniform on the sphere: a normalised 3-D Gaussian vector.
inline Eigen::Vector3d RandomUnitVector(RandomStream& rng) {
  const Eigen::Vector3d v(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
  return v.normalized();
}

/// Uniform on SO(3): a normalised 4-D Gaussian vector as a quaternion (Shoemake 1992).
inline Eigen::Quaterniond RandomRotation(RandomStream& rng) {
  return Eigen::Quaterniond(rng.Gaussian(), rng.Gaussian(), rng.Gaussian(), rng.Gaussian()).normalized();
}

/// b turned by a small random rotation with 1σ `sigma_rad` about each axis ⊥ b: the unit vector of
/// b + σ n⊥, n⊥ the part of an N(0, I₃) vector ⊥ b, so its error covariance is σ² (I − b bᵀ) to
/// first order (Shuster's QUEST measurement model).
inline Eigen::Vector3d NoisyUnitVector(const Eigen::Vector3d& b, double sigma_rad, RandomStream& rng) {
  const Eigen::Vector3d n(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
  return (b + sigma_rad * (n - n.dot(b) * b)).normalized();
}

}  // namespace magsim::test
