#pragma once
/// Truncation error of a spherical-harmonic model along an orbit track: the field of degree N
/// against the same coefficients at a higher "truth" degree (the papers' accuracy-vs-cost trade,
/// Navabi & Barati Section 5, Filipski & Varatharajoo Section 5). Used by the `degree_cost` study
/// and by `magsim field --recommend-degree`; the `truncation` study needs signed amplitude
/// differences, per-axis deviations and per-sample series, and computes them itself.
#include <span>
#include <vector>

#include "environment/track_fields.hpp"

namespace magsim {

struct TruncationErrors {
  int degree{0};
  double max_vector_error_T{0.0};              ///< max over samples of |B_N − B_truth| [T]
  double max_intensity_error_T{0.0};           ///< max of | |B_N| − |B_truth| | [T]
  double mean_intensity_error_percent{0.0};    ///< mean of 100 | |B_N| − |B_truth| | / |B_truth| [%]
  double max_intensity_error_percent{0.0};     ///< max of the same [%]
};

/// Errors of each degree in `degrees` against `truth_degree` (≤ the file's maximum).
std::vector<TruncationErrors> TruncationErrorsAlongTrack(const ModelSet& models, const OrbitTrack& track,
                                                         int truth_degree, std::span<const int> degrees);

/// The lowest degree whose max_vector_error_T ≤ budget_T; 0 when none qualifies.
int LowestDegreeWithin(std::span<const TruncationErrors> errors, double budget_T);

}  // namespace magsim
