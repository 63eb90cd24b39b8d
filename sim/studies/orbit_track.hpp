#pragma once
/// Sampled circular-orbit tracks and the paper's field models evaluated along them, for the studies
/// (paper Sections 4.2-4.4) and `magsim field --recommend-degree`.
///
/// Geometry: the circular two-body orbit of orbits/orbit.hpp (radius = 6378.137 km + altitude,
/// r_I = R3(−Ω) R1(−i) [cos u, sin u, 0]ᵀ r, u = u0 + n t), no nodal drift. Unlike CircularOrbit it
/// also accepts altitude 0 (a fictitious surface "orbit" used by the altitude sweeps of Figs. 8-12).
/// Earth rotation: I → E by GMST only (fieldmodels/frames.hpp). The coefficients are frozen at the
/// epoch for a whole track (secular variation over the 30 orbits of the longest study, ≈ 2 days,
/// changes B by < 1 nT).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fieldmodels/field_model.hpp"
#include "core/time.hpp"

namespace magsim {

struct OrbitTrackSpec {
  double altitude_m{500e3};       ///< above the WGS-84 equatorial radius [m], ≥ 0
  double inclination_rad{0.0};    ///< [rad]
  double raan_rad{0.0};           ///< right ascension of the ascending node [rad]
  double arg_latitude_rad{0.0};   ///< argument of latitude at t = 0 [rad]
  UtcTime epoch;                  ///< t = 0
};

/// Positions and frames at each sample time.
struct OrbitTrack {
  OrbitTrackSpec spec;
  double radius_m{0.0};
  double mean_motion_rad_s{0.0};
  std::vector<double> time_s;
  std::vector<double> arg_latitude_rad;   ///< u(t), not wrapped
  std::vector<Eigen::Vector3d> r_E_m;     ///< ECEF position [m]
  std::vector<Eigen::Matrix3d> R_OE;      ///< ECEF → orbital frame O
  std::vector<Eigen::Matrix3d> R_IE;      ///< ECEF → inertial frame I

  std::size_t size() const { return time_s.size(); }
};

/// Throws InputError for a negative or non-finite altitude.
OrbitTrack SampleOrbitTrack(const OrbitTrackSpec& spec, std::span<const double> times_s);

/// The period 2π/n of the spec's orbit [s]; throws as SampleOrbitTrack does.
double OrbitPeriod_s(const OrbitTrackSpec& spec);

/// `count` samples t = k·step_s, k = 0 … count − 1.
std::vector<double> UniformTimes(double step_s, std::size_t count);

/// ⌈duration_s / step_s⌉: the UniformTimes count that covers `duration_s` (one more includes its end).
std::size_t StepsToCover(double duration_s, double step_s);

/// The models of the paper's comparisons (Sections 2.2-2.6), in its order.
enum class PaperModel { kSimplifiedDipole, kCenteredDipole, kDipole, kQuadrupole, kOctupole, kSedecimupole, kReference };
inline constexpr PaperModel kPaperModels[] = {PaperModel::kSimplifiedDipole, PaperModel::kCenteredDipole,
                                              PaperModel::kDipole,           PaperModel::kQuadrupole,
                                              PaperModel::kOctupole,         PaperModel::kSedecimupole,
                                              PaperModel::kReference};
// The studies take the reference as the last entry (B.back()).
static_assert(kPaperModels[std::size(kPaperModels) - 1] == PaperModel::kReference);
/// CSV/JSON name: simplified_dipole, centered_dipole, dipole, quadrupole, octupole, sedecimupole, reference.
std::string PaperModelName(PaperModel model);

/// One coefficient file at one epoch, truncated every way the studies need (each truncation built once,
/// on first use; not thread-safe).
class ModelSet {
 public:
  ModelSet(std::shared_ptr<const CoefficientModel> model, double decimal_year);
  /// Field of a spherical-harmonic truncation (kind, degree as in GeomagneticField).
  const GeomagneticField& Truncation(FieldKind kind, int degree = 0) const;
  const CoefficientModel& model() const { return *model_; }
  double decimal_year() const { return decimal_year_; }

 private:
  std::shared_ptr<const CoefficientModel> model_;
  double decimal_year_;
  mutable std::vector<std::unique_ptr<GeomagneticField>> cache_;
};

/// B in ECEF [T] of `field` at every track point (batch API).
std::vector<Eigen::Vector3d> FieldAlongTrack_E(const GeomagneticField& field, const OrbitTrack& track);

/// B in the orbital frame [T] of a paper model at every track point; the simplified dipole is paper
/// Eq. 15 with the phase = argument of latitude, the others are rotated from ECEF.
std::vector<Eigen::Vector3d> PaperModelAlongTrack_O(PaperModel model, const ModelSet& models, const OrbitTrack& track);

/// 100 · | |B| − |B_ref| | / |B_ref| per sample [%] (the papers' relative intensity error).
std::vector<double> RelativeIntensityErrorPercent(std::span<const Eigen::Vector3d> B,
                                                  std::span<const Eigen::Vector3d> B_ref);

struct MeanMax {
  double mean{0.0};
  double max{0.0};
};
MeanMax MeanAndMax(std::span<const double> values);

}  // namespace magsim
