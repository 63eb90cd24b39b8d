#include "field_request.hpp"

#include <memory>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/io/general_format.hpp"

namespace magsim {

std::string ArgumentStyle::Name(std::string_view snake_name) const {
  if (!command_line) return std::string(snake_name);
  std::string flag = "--";
  for (const char c : snake_name) flag += c == '_' ? '-' : c;
  return flag;
}

std::string ArgumentStyle::With(std::string_view snake_name, std::string_view value) const {
  return Name(snake_name) + (command_line ? " " : "=") + ClipForMessage(value);
}

PointCoordinates ParsePointCoordinates(const std::string& text, const ArgumentStyle& style) {
  if (text == "geodetic") return PointCoordinates::kGeodetic;
  if (text == "geocentric") return PointCoordinates::kGeocentric;
  throw InputError(style.With("coords", text) + ": must be geodetic or geocentric");
}

GeomagneticField MakeRequestedField(const FieldRequest& r, const ArgumentStyle& style) {
  if (r.degree != 0 && !r.kind.empty()) {
    throw InputError(style.Name("degree") + " and " + style.Name("kind") + " are mutually exclusive");
  }
  const FieldKind kind = r.degree != 0 ? FieldKind::kDegree
                         : r.kind.empty() ? FieldKind::kReference
                                          : ParseFieldKind(r.kind, style.Name("kind"));
  if (kind == FieldKind::kReference && !r.kind.empty()) {
    throw InputError(style.With("kind", "reference") + ": omit " + style.Name("kind") + " to use the full reference model");
  }
  const std::string degree_text = std::to_string(r.degree);
  if (kind == FieldKind::kDegree && r.degree < 1) throw InputError(style.With("degree", degree_text) + ": must be ≥ 1");
  std::shared_ptr<const CoefficientModel> model;
  try {
    model = LoadModel(r.model, r.data_dir);
  } catch (const InputError& e) {
    throw InputError(style.With("model", r.model) + ": " + e.what());
  }
  const int degree = [&] {
    try {
      return TruncationDegree(kind, r.degree, model->max_degree());
    } catch (const InputError& e) {
      const std::string argument = kind == FieldKind::kDegree ? style.With("degree", degree_text) : style.With("kind", r.kind);
      throw InputError(argument + ": " + e.what() + " (" + model->source_path() + ")");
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
