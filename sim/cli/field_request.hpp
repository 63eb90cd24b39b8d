#pragma once
/// The arguments of `magsim field` and of the Python module's `magsim.field`, checked in one place so
/// both accept the same values and give the same rules in their messages: the model, its truncation
/// (a degree or a named kind), the point coordinates and the ranges of the point columns. Messages
/// name an argument the way its caller spells it: `--degree 0` on the command line, `degree=0` in
/// Python.
#include <optional>
#include <string>

#include "fieldmodels/field_model.hpp"
#include "fieldmodels/point_fields.hpp"
#include "sim/io/argument_style.hpp"

namespace magsim {

struct FieldRequest {
  std::string model;                  ///< name (IGRF14, WMM2025, …) or path of a .SHC/.COF file
  std::optional<int> degree;          ///< truncation degree; empty: not given
  std::string kind;                   ///< named truncation; empty: not given (→ the full reference model)
  std::string data_dir;               ///< searched first for a model name; may be empty
  bool allow_outside_validity{false};  ///< extrapolate (with a warning) instead of refusing
};

/// "geodetic" or "geocentric"; throws InputError naming the `coords` argument otherwise.
PointCoordinates ParsePointCoordinates(const std::string& text, const ArgumentStyle& style);

/// The model of `request`, truncated as asked. Throws InputError naming the argument at fault (an
/// unknown or unreadable model, a degree below 1 or above the file's, an unknown kind, both a degree
/// and a kind, kind "reference").
GeomagneticField MakeRequestedField(const FieldRequest& request, const ArgumentStyle& style);

/// "must be within [min, max]<unit note>", the rule of a point column.
std::string RangeRule(const PointColumnRule& rule);

/// The message tail for a decimal year outside the model's validity window: `validity_error` (the
/// model's InputError text) and how to extrapolate anyway.
std::string OutsideValidityRule(const std::string& validity_error, const ArgumentStyle& style);

}  // namespace magsim
