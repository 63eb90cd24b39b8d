#include "field_model.hpp"

#include <array>
#include <utility>

#include "core/input_error.hpp"

namespace magsim {
namespace {

constexpr std::array<std::pair<FieldKind, const char*>, 7> kKindNames = {{
    {FieldKind::kReference, "reference"},
    {FieldKind::kCenteredDipole, "centered_dipole"},
    {FieldKind::kDipole, "dipole"},
    {FieldKind::kQuadrupole, "quadrupole"},
    {FieldKind::kOctupole, "octupole"},
    {FieldKind::kSedecimupole, "sedecimupole"},
    {FieldKind::kDegree, "degree"},
}};

}  // namespace

std::vector<std::string> FieldKindNames() {
  std::vector<std::string> names;
  for (const auto& entry : kKindNames) names.emplace_back(entry.second);
  return names;
}

FieldKind ParseFieldKind(const std::string& name, const std::string& what) {
  for (const auto& [kind, text] : kKindNames) {
    if (name == text) return kind;
  }
  std::string expected;  // "a, b, … or z"
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    expected += (i == 0 ? "" : i + 1 == kKindNames.size() ? " or " : ", ") + std::string(kKindNames[i].second);
  }
  throw InputError(what + " = " + QuoteForMessage(name) + ": unknown field model kind (expected " + expected + ")");
}

std::string FieldKindName(FieldKind kind) {
  for (const auto& [k, text] : kKindNames) {
    if (k == kind) return text;
  }
  return "?";
}

int TruncationDegree(FieldKind kind, int degree, int file_max_degree) {
  int n = 0;
  switch (kind) {
    case FieldKind::kReference: n = file_max_degree; break;
    case FieldKind::kCenteredDipole:
    case FieldKind::kDipole: n = 1; break;
    case FieldKind::kQuadrupole: n = 2; break;
    case FieldKind::kOctupole: n = 3; break;
    case FieldKind::kSedecimupole: n = 4; break;
    case FieldKind::kDegree: n = degree; break;
  }
  if (n < 1 || n > file_max_degree) {
    throw InputError("degree = " + std::to_string(n) + ": must be between 1 and the file's maximum degree " +
                     std::to_string(file_max_degree));
  }
  return n;
}

GeomagneticField::GeomagneticField(std::shared_ptr<const CoefficientModel> model, FieldKind kind, int degree,
                                   ValidityPolicy policy)
    : model_(std::move(model)),
      kind_(kind),
      degree_(TruncationDegree(kind, degree, model_->max_degree())),
      policy_(policy) {}

void GeomagneticField::SetDecimalYear(double decimal_year) {
  if (evaluator_ && decimal_year == decimal_year_) return;
  // The evaluator reads degrees ≤ degree_ only, so the full set needs no truncated copy.
  GaussCoefficients c = model_->At(decimal_year, policy_);
  if (kind_ == FieldKind::kCenteredDipole) {
    c.g_nT[TriangularIndex(1, 1)] = 0.0;
    c.h_nT[TriangularIndex(1, 1)] = 0.0;
  }
  evaluator_.emplace(c, degree_);
  decimal_year_ = decimal_year;
}

std::string GeomagneticField::Label() const {
  return model_->name() + " " + FieldKindName(kind_) + " (n = " + std::to_string(degree_) + ")";
}

}  // namespace magsim
