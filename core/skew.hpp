#pragma once
/// The cross-product matrix: Skew(a) · b = a × b for any b, i.e.
///   Skew(a) = [[0, −a_z, a_y], [a_z, 0, −a_x], [−a_y, a_x, 0]]   (skew-symmetric: Skewᵀ = −Skew).
/// Written [a×] in the estimation texts (Markley & Crassidis 2014, §2.1). Frame-free: the result is
/// in the frame of `a`. Never throws; no allocation.
#include <Eigen/Core>

namespace magsim {

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  return (Eigen::Matrix3d() << 0.0, -a.z(), a.y(),  //
          a.z(), 0.0, -a.x(),                       //
          -a.y(), a.x(), 0.0)
      .finished();
}

}  // namespace magsim
