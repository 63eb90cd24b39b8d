#pragma once
/// The paper's field models evaluated along a sampled orbit track (orbits/orbit_track.hpp), for the
/// studies of paper Sections 4.2-4.4 and `magsim field --recommend-degree`. The coefficients are
/// frozen at the epoch for a whole track (secular variation over the 30 orbits of the longest study,
/// ≈ 2 days, changes B by < 1 nT).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fieldmodels/field_model.hpp"
#include "orbits/orbit_track.hpp"

namespace magsim {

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
