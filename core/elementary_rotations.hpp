#pragma once
/// Passive elementary rotations of docs/conventions.md "Attitude angles": R_k(a) maps coordinates in a
/// frame A to coordinates in the frame obtained by turning A through +a about its own k axis.
///   R1(a) = [[1,0,0],[0,c,s],[0,−s,c]]   R2(a) = [[c,0,−s],[0,1,0],[s,0,c]]   R3(a) = [[c,s,0],[−s,c,0],[0,0,1]]
#include <cmath>

#include <Eigen/Core>

namespace magsim {

inline Eigen::Matrix3d R1(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return (Eigen::Matrix3d() << 1, 0, 0, 0, c, s, 0, -s, c).finished();
}

inline Eigen::Matrix3d R2(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return (Eigen::Matrix3d() << c, 0, -s, 0, 1, 0, s, 0, c).finished();
}

inline Eigen::Matrix3d R3(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return (Eigen::Matrix3d() << c, s, 0, -s, c, 0, 0, 0, 1).finished();
}

}  // namespace magsim
