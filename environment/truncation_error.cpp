#include "truncation_error.hpp"

#include <algorithm>
#include <cmath>

namespace magsim {

std::vector<TruncationErrors> TruncationErrorsAlongTrack(const ModelSet& models, const OrbitTrack& track,
                                                         int truth_degree, std::span<const int> degrees) {
  const std::vector<Eigen::Vector3d> B_truth = FieldAlongTrack_E(models.Truncation(FieldKind::kDegree, truth_degree), track);
  std::vector<TruncationErrors> out;
  for (int degree : degrees) {
    const std::vector<Eigen::Vector3d> B = FieldAlongTrack_E(models.Truncation(FieldKind::kDegree, degree), track);
    TruncationErrors e;
    e.degree = degree;
    const std::vector<double> relative = RelativeIntensityErrorPercent(B, B_truth);
    const MeanMax stats = MeanAndMax(relative);
    e.mean_intensity_error_percent = stats.mean;
    e.max_intensity_error_percent = stats.max;
    for (std::size_t k = 0; k < B.size(); ++k) {
      e.max_vector_error_T = std::max(e.max_vector_error_T, (B[k] - B_truth[k]).norm());
      e.max_intensity_error_T = std::max(e.max_intensity_error_T, std::fabs(B[k].norm() - B_truth[k].norm()));
    }
    out.push_back(e);
  }
  return out;
}

int LowestDegreeWithin(std::span<const TruncationErrors> errors, double budget_T) {
  int best = 0;
  for (const TruncationErrors& e : errors) {
    if (e.max_vector_error_T <= budget_T && (best == 0 || e.degree < best)) best = e.degree;
  }
  return best;
}

}  // namespace magsim
