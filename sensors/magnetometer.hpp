#pragma once
/// Three-axis magnetometer fixed to the body, sampled at the control period (docs/conventions.md
/// "Sensors, laws and orbits"):
///   b = sat_range( quantize( R_SB·(I + diag(scale))·B_true_B + bias + noise + C_rod·m_on ) )
/// B_true_B is the TRUE field in body axes. R_SB is the small 3-2-1 rotation of the sensor axes
/// relative to B (misalignment; the flight software does not know it and reads b as body axes).
/// noise is white Gaussian, independent per axis and sample (1σ). C_rod·m_on is the field the rods'
/// own dipole adds at the sensor while they are on when it samples (m_on = 0 when they are off).
/// quantize rounds each axis to the nearest multiple of the resolution; sat clips each axis to
/// ±range. Units: T and A·m² here (nT in the configuration, converted once by the loader).
/// Never throws; finite inputs give finite outputs. Sources: the error classes of Basilisk's
/// magnetometer and S2E's MagSensor (noise, bias, misalignment, scale, range, rod interference).
#include <array>
#include <limits>

#include <Eigen/Core>

#include "core/random_stream.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"

namespace magsim {

struct MagnetometerConfig {                                  // section `sensors.magnetometer`
  double noise_T{0.0};                                       ///< white noise 1σ per axis [T]
  std::array<double, 3> bias_T{0, 0, 0};                     ///< constant bias per axis [T]
  std::array<double, 3> misalignment_rad{0, 0, 0};           ///< 3-2-1 angles (x, y, z) of the sensor rel. B [rad]
  std::array<double, 3> scale_factor{0, 0, 0};               ///< fractional scale error per axis [-]
  double resolution_T{0.0};                                  ///< quantization step, 0 = none [T]
  double range_T{std::numeric_limits<double>::infinity()};   ///< saturation per axis, inf = none [T]
  std::array<double, 9> rod_coupling_T_per_Am2{0, 0, 0, 0, 0, 0, 0, 0, 0};  ///< C_rod, row-major [T/(A·m²)]
  bool operator==(const MagnetometerConfig&) const = default;
  /// True when the reading equals B_true_B exactly (the defaults).
  bool Ideal() const { return *this == MagnetometerConfig{}; }

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Number("noise_nT", noise_T).Unit(units::kNanotesla).In(Range::Closed(0, 1e5)).Doc("white Gaussian noise, 1σ per axis"));
    v(Vector3("bias_nT", bias_T).Unit(units::kNanotesla).In(Range::Closed(-1e6, 1e6)).Doc("constant bias per axis"));
    v(Vector3("misalignment_deg", misalignment_rad).Unit(units::kDegrees).In(Range::Closed(-10, 10))
          .Doc("small 3-2-1 rotation (x, y, z angles) of the sensor axes relative to B"));
    v(Vector3("scale_factor", scale_factor).In(Range::Open(-0.5, 0.5)).Doc("fractional scale error per axis"));
    v(Number("resolution_nT", resolution_T).Unit(units::kNanotesla).In(Range::Closed(0, 1e4))
          .Doc("quantization step (0 = none)"));
    v(Number("range_nT", range_T).Unit(units::kNanotesla).In(Range::PositiveOrUnlimited())
          .Doc("saturation per axis"));
    v(Matrix3("rod_coupling_nT_per_Am2", rod_coupling_T_per_Am2).Unit(units::kNanoteslaPerAm2)
          .In(Range::Closed(-1e6, 1e6)).Doc("C_rod: the field the rods add to the reading while they are on"));
  }
};

class Magnetometer {
 public:
  explicit Magnetometer(const MagnetometerConfig& config);

  /// One sample: the reading [T] for the true body field B_true_B_T [T] and the rods' dipole m_on_B_Am2
  /// [A·m²] if they are on at the sampling instant (zero otherwise). Draws three deviates from `noise`
  /// when noise_T > 0, none otherwise. An ideal sensor returns B_true_B_T bit for bit.
  Eigen::Vector3d Read(const Eigen::Vector3d& B_true_B_T, const Eigen::Vector3d& m_on_B_Am2, RandomStream& noise) const;

 private:
  MagnetometerConfig config_;
  bool ideal_;
  Eigen::Matrix3d R_SB_scale_;   ///< R_SB·(I + diag(scale)) [-]
  Eigen::Vector3d bias_T_;       ///< [T]
  Eigen::Matrix3d C_rod_;        ///< [T/(A·m²)]
};

}  // namespace magsim
