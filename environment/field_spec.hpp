#pragma once
/// A field model as a scenario names it — a coefficient file (a model name such as IGRF14, or a
/// path) and a truncation — or the orbital-frame simplified dipole of paper Eq. 15; and the `field`
/// section: the truth model, the data directory and the validity policy.
#include <array>
#include <string>
#include <string_view>

#include "core/enum_names.hpp"
#include "core/schema.hpp"
#include "fieldmodels/field_model.hpp"

namespace magsim {

/// The model a scenario flies when it names none: the newest IGRF the repository ships (valid
/// 2025.0–2030.0), so a run dated today works without a field section.
inline constexpr std::string_view kDefaultFieldModel = "IGRF14";

/// The truncations of fieldmodels/field_model.hpp plus the simplified dipole (an on-board model only).
enum class FieldModelKind {
  kReference, kCenteredDipole, kDipole, kQuadrupole, kOctupole, kSedecimupole, kDegree, kSimplifiedDipole
};
inline constexpr std::array<EnumName<FieldModelKind>, 8> kFieldModelKindNames{{
    {FieldModelKind::kReference, "reference"},
    {FieldModelKind::kCenteredDipole, "centered_dipole"},
    {FieldModelKind::kDipole, "dipole"},
    {FieldModelKind::kQuadrupole, "quadrupole"},
    {FieldModelKind::kOctupole, "octupole"},
    {FieldModelKind::kSedecimupole, "sedecimupole"},
    {FieldModelKind::kDegree, "degree"},
    {FieldModelKind::kSimplifiedDipole, "simplified_dipole"},
}};

/// The spherical-harmonic truncation of a kind other than kSimplifiedDipole.
FieldKind HarmonicKind(FieldModelKind kind);

struct FieldSpec {
  std::string model{std::string(kDefaultFieldModel)};  ///< model name (data search path) or coefficient file path
  FieldModelKind kind{FieldModelKind::kReference};
  int degree{0};                       ///< kind = degree: 1 … the file's maximum
  bool operator==(const FieldSpec&) const = default;

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(String("model", model).Doc("model name (IGRF12, IGRF13, IGRF14, WMM2010 … WMM2025) or a .SHC/.COF path; default IGRF14"));
    v(Enum("kind", kind, kFieldModelKindNames)
          .Doc("truncation: reference = the file's full degree; degree with `degree: N`; simplified_dipole (paper Eq. 15) only on board"));
    v.When(kind == FieldModelKind::kDegree, "kind: degree", [&] {
      v(Integer("degree", degree).In(1, 16).Required().Doc("spherical-harmonic degree (at most the file's maximum)"));
    });
  }
};

struct FieldConfig {                   // section `field`
  std::string data_dir;                ///< searched first for model names ("" = none)
  FieldSpec truth;                     ///< the real field of the simulation
  bool allow_outside_validity{false};  ///< extrapolate beyond a model's validity window (with a warning)

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    v(String("data_dir", data_dir).Doc("a directory searched first for model names"));
    v(Section("truth", truth).Doc("the field the plant and the actuators see"));
    v(Bool("allow_outside_validity", allow_outside_validity)
          .Doc("run outside a model's validity window (extrapolating, with a warning) instead of refusing"));
  }
};

}  // namespace magsim
