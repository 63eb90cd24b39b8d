#pragma once
/// Direct evaluation of the spherical-harmonic main field B = −∇V (paper Eqs. 4–5, 12) in Schmidt
/// semi-normalisation, from an Earth-fixed position.
///
/// Formulation (why it has no pole singularity and no trig or pow calls): write the Schmidt
/// function as P_n^m(cos θ) = sin^m θ · Q_n^m(cos θ), with Q a polynomial obtained by the standard
/// three-term recursion in n, and carry sin^m θ · (cos mφ, sin mφ) = Re/Im((x + i y)/r)^m, which are
/// polynomials in the Cartesian position. The 1/sin θ of B_φ (Eq. 5) then cancels analytically
/// against one power of sin^m θ, so B is finite and continuous at θ = 0, π. Powers (a/r)^(n+2) are
/// built by multiplication. Accuracy: agrees with the official WMM test values to < 0.06 nT (tests).
///
/// Evaluation never throws and never allocates; the constructor does all table work.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "coefficients.hpp"
#include "core/constants.hpp"
#include "fieldmodels/column_sweep.hpp"

namespace magsim {

/// Field in local geocentric spherical components (frame S of docs/conventions.md).
struct SphericalField {
  double B_r_T{0.0};      ///< radial (up) [T]
  double B_theta_T{0.0};  ///< along +θ̂ (south) [T]
  double B_phi_T{0.0};    ///< along +φ̂ (east) [T]
};

class SphericalHarmonicField {
 public:
  /// Uses degrees 1..degree of `coefficients` (degree ≤ coefficients.degree).
  SphericalHarmonicField(const GaussCoefficients& coefficients, int degree);

  int degree() const { return degree_; }

  /// B in ECEF [T] at ECEF position r_E [m] (r_E ≠ 0).
  Eigen::Vector3d FieldEcef(const Eigen::Vector3d& r_E_m) const;

  /// Same, in geocentric spherical components at the same point. At the poles (x = y = 0) the
  /// θ̂/φ̂ basis is the one of longitude 0.
  SphericalField FieldSpherical(const Eigen::Vector3d& r_E_m) const;

  /// Many points at once (vectorised across points); the spans must have equal size.
  void FieldEcefBatch(std::span<const Eigen::Vector3d> r_E_m, std::span<Eigen::Vector3d> B_E_T) const;

  /// Structure-of-arrays batch: x, y, z [m] in, Bx, By, Bz [T] out, all of length `count`.
  void FieldEcefBatch(std::size_t count, const double* x_m, const double* y_m, const double* z_m, double* Bx_T,
                      double* By_T, double* Bz_T) const;

  /// Row stride of the tables: kMaxDegree + 1 orders rounded up to even (zero padding).
  static constexpr int kRowStride = field_kernel::kRowStride;

  /// Tables indexed by n·kRowStride + m (a row n is contiguous in m, padded with zeros).
  struct Tables {
    std::vector<double> g, h;          // [T]
    std::vector<double> alpha, beta;   // Q_n^m = α t Q_{n−1}^m − β Q_{n−2}^m  (m < n)
    std::vector<double> g_n, h_n;      // n·g, n·h [T]
    std::vector<double> g_c, h_c;      // √(n² − m²)·g, √(n² − m²)·h [T]
    std::vector<double> q_nn;          // Q_n^n, per n
    std::vector<double> k_g0;          // √(n(n+1)/2) g_n^0 [T], per n
  };

  /// The tables as the batch kernels read them (plain pointers into this object: valid while it
  /// lives unchanged). FieldEcefBatch passes them to the kernel; tests run each kernel copy on them.
  field_kernel::KernelTables kernel_tables() const;

 private:
  int degree_;
  Tables tables_;
};

}  // namespace magsim
