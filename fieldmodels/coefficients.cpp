#include "coefficients.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/input_error.hpp"

namespace magsim {

GaussCoefficients::GaussCoefficients(int max_degree)
    : degree(max_degree),
      g_nT(TriangularIndex(max_degree + 1, 0), 0.0),
      h_nT(TriangularIndex(max_degree + 1, 0), 0.0) {}

CoefficientModel CoefficientModel::FromEpochs(std::string name, std::string source_path,
                                              std::vector<double> epochs_year, std::vector<GaussCoefficients> sets) {
  CoefficientModel m;
  m.name_ = std::move(name);
  m.source_path_ = std::move(source_path);
  m.format_ = Format::kShc;
  m.max_degree_ = sets.empty() ? 0 : sets.front().degree;
  m.valid_from_year_ = epochs_year.front();
  m.valid_to_year_ = epochs_year.back();
  m.epochs_year_ = std::move(epochs_year);
  m.sets_ = std::move(sets);
  return m;
}

CoefficientModel CoefficientModel::FromSecularVariation(std::string name, std::string source_path,
                                                        double epoch_year, GaussCoefficients main_field,
                                                        GaussCoefficients secular_variation) {
  CoefficientModel m;
  m.name_ = std::move(name);
  m.source_path_ = std::move(source_path);
  m.format_ = Format::kCof;
  m.max_degree_ = main_field.degree;
  m.valid_from_year_ = epoch_year;
  m.valid_to_year_ = epoch_year + 5.0;
  m.epochs_year_ = {epoch_year};
  m.sets_ = {std::move(main_field)};
  m.sv_ = {std::move(secular_variation)};
  return m;
}

bool CoefficientModel::IsValidAt(double t) const { return t >= valid_from_year_ && t <= valid_to_year_; }

void CoefficientModel::CheckValidity(double t, ValidityPolicy policy) const {
  if (IsValidAt(t)) return;
  std::ostringstream msg;
  msg.precision(10);
  msg << "model " << ClipForMessage(name_) << " (" << ClipForMessage(source_path_) << ") is valid from " << valid_from_year_ << " to "
      << valid_to_year_ << "; the requested time " << t << " is outside it";
  if (policy == ValidityPolicy::kReject) {
    throw InputError(msg.str());  // the caller adds how its users opt in to extrapolation
  }
  if (!warned_->exchange(true)) {
    std::fprintf(stderr, "warning: %s; extrapolating linearly\n", msg.str().c_str());
  }
}

GaussCoefficients CoefficientModel::At(double t, ValidityPolicy policy) const {
  CheckValidity(t, policy);
  GaussCoefficients out(max_degree_);
  if (format_ == Format::kCof) {
    const double dt = t - epochs_year_.front();
    for (std::size_t k = 0; k < out.g_nT.size(); ++k) {
      out.g_nT[k] = sets_[0].g_nT[k] + sv_[0].g_nT[k] * dt;
      out.h_nT[k] = sets_[0].h_nT[k] + sv_[0].h_nT[k] * dt;
    }
    return out;
  }
  if (epochs_year_.size() == 1) return sets_.front();
  // Segment [i, i+1] containing t; outside the window the first or last segment extends.
  const auto upper = std::upper_bound(epochs_year_.begin(), epochs_year_.end(), t);
  std::size_t i = upper == epochs_year_.begin() ? 0 : static_cast<std::size_t>(upper - epochs_year_.begin()) - 1;
  i = std::min(i, epochs_year_.size() - 2);
  const double w = (t - epochs_year_[i]) / (epochs_year_[i + 1] - epochs_year_[i]);
  for (std::size_t k = 0; k < out.g_nT.size(); ++k) {
    out.g_nT[k] = sets_[i].g_nT[k] + w * (sets_[i + 1].g_nT[k] - sets_[i].g_nT[k]);
    out.h_nT[k] = sets_[i].h_nT[k] + w * (sets_[i + 1].h_nT[k] - sets_[i].h_nT[k]);
  }
  return out;
}

}  // namespace magsim
