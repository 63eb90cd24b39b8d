#pragma once
/// A field model as the closed loop uses it: B in the inertial frame at the spacecraft, from either a
/// spherical-harmonic model (evaluated in ECEF, rotated by GMST) or the simplified dipole of paper
/// Eq. 15 (defined in the orbital frame). Coefficients are interpolated once, at the scenario epoch:
/// over a run of hours the secular variation changes the field by < 0.01 nT.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/time.hpp"
#include "environment/field_spec.hpp"
#include "fieldmodels/field_model.hpp"

namespace magsim {

/// Where the spacecraft is, in the frames a field model may need (computed once per step).
struct OrbitSample {
  Eigen::Vector3d r_I_m;        ///< position in I [m]
  Eigen::Vector3d r_E_m;        ///< position in E [m]
  Eigen::Matrix3d R_IE;         ///< ECEF → inertial
  Eigen::Matrix3d R_OI;         ///< inertial → orbital
  double arg_latitude_rad{0};   ///< u(t) [rad]
};

/// What a field source needs to know of the run.
struct FieldRunContext {
  std::string data_dir;               ///< field.data_dir
  bool allow_outside_validity{false}; ///< field.allow_outside_validity
  UtcTime epoch;                      ///< the run's start
  double duration_s{0.0};             ///< the run's length [s]
  double circle_radius_m{0.0};        ///< the simplified dipole's reference circle: orbit radius [m]
  double circle_inclination_rad{0.0}; ///< … and its inclination [rad]
  std::string config_file;            ///< names the configuration in validity errors
};

class FieldSource {
 public:
  /// Resolves the file through the data search path and checks that the run, epoch to
  /// epoch + duration_s, lies in the model's validity window (InputError naming the key).
  /// `model_key` is the key that named the model (`field.truth.model`, `loops[1].model.model`): a run
  /// outside the validity window is refused naming it.
  FieldSource(const FieldSpec& spec, const FieldRunContext& run, std::string_view model_key = "field.truth.model");

  Eigen::Vector3d Field_I_T(const OrbitSample& s) const;
  /// B_I_T[i] = Field_I_T(samples[i]) for every i, bit for bit: a spherical-harmonic model through the
  /// batch evaluator (which equals the single-point one, fieldmodels/spherical_harmonic.hpp), at a
  /// fraction of the cost per point. `r_E_scratch` holds the positions (resized as needed).
  void Field_I_T(std::span<const OrbitSample> samples, std::span<Eigen::Vector3d> B_I_T,
                 std::vector<Eigen::Vector3d>& r_E_scratch) const;
  const FieldSpec& spec() const { return spec_; }
  /// Resolved coefficient file ("" for the simplified dipole).
  std::string file() const;
  std::string Label() const;
  /// The degree-1 Gauss coefficients (g10, g11, h11) at the epoch [nT] (the dipole axis of the
  /// B-dot gain k*); zeros for the simplified dipole, which has no coefficient file.
  Eigen::Vector3d DegreeOneAtEpoch_nT() const;

 private:
  FieldSpec spec_;
  std::optional<GeomagneticField> harmonic_;
  double orbit_radius_m_{0.0};
  double inclination_rad_{0.0};
};

}  // namespace magsim
