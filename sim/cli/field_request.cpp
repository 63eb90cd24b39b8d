#include "field_request.hpp"

#include <memory>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/io/general_format.hpp"

namespace magsim {

PointCoordinates ParsePointCoordinates(const std::string& text, const ArgumentStyle& style) {
  if (text == "geodetic") return PointCoordinates::kGeodetic;
  if (text == "geocentric") return PointCoordinates::kGeocentric;
  throw InputError(style.With("coords", text) + ": must be geodetic or geocentric");
}

GeomagneticField MakeRequestedField(const FieldRequest& r, const ArgumentStyle& style) {
  if (r.degree && !r.kind.empty()) {
    throw InputError(style.Name("degree") + " and " + style.Name("kind") + " are mutually exclusive");
  }
  const FieldKind kind = r.degree ? FieldKind::kDegree
                         : r.kind.empty() ? FieldKind::kReference
                                          : ParseFieldKind(r.kind, style.Name("kind"));
  if (kind == FieldKind::kReference && !r.kind.empty()) {
    throw InputError(style.With("kind", "reference") + ": omit " + style.Name("kind") + " to use the full reference model");
  }
  const int degree_asked = r.degree.value_or(0);
  const std::string degree_text = std::to_string(degree_asked);
  if (kind == FieldKind::kDegree && degree_asked < 1) throw InputError(style.With("degree", degree_text) + ": must be ≥ 1");
  std::shared_ptr<const CoefficientModel> model;
  try {
    model = LoadModel(r.model, r.data_dir);
  } catch (const InputError& e) {
    throw InputError(style.With("model", r.model) + ": " + e.what());
  }
  const int degree = [&] {
    try {
      return TruncationDegree(kind, degree_asked, model->max_degree());
    } catch (const InputError& e) {
      const std::string argument = kind == FieldKind::kDegree ? style.With("degree", degree_text) : style.With("kind", r.kind);
      throw InputError(argument + ": " + e.what() + " (" + ClipForMessage(model->source_path()) + ")");
    }
  }();
  return GeomagneticField(model, kind, degree,
                          r.allow_outside_validity ? ValidityPolicy::kWarnAndExtrapolate : ValidityPolicy::kReject);
}

std::string RangeRule(const PointColumnRule& rule) {
  return "must be within [" + FormatDouble(rule.min) + ", " + FormatDouble(rule.max) + "]" + rule.unit_note;
}

std::string OutsideValidityRule(const std::string& validity_error, const ArgumentStyle& style) {
  return validity_error + " (pass " + (style.command_line ? "--allow-outside-validity" : "allow_outside_validity=True") +
         " to extrapolate)";
}

}  // namespace magsim
