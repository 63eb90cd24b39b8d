#pragma once
/// One description per configuration struct, read by several visitors (the YAML loader, the YAML and
/// JSON echoes of the resolved configuration, the generated docs/configuration.md). A struct declares
/// its keys once, in a member template
///
///   template <class V> void Describe(V& v) {
///     v(Number("noise_nT", noise_T).Unit(kNanotesla).In(Range::Closed(0, 1e5)).Doc("white noise, 1σ per axis"));
///     v.When(method == Method::kPitchOffset, "unloading.method: pitch_offset", [&] { v(Number(...)); });
///   }
///
/// and, where a rule spans several keys, `void Validate(schema::Checker&) const`. Every field names its
/// key as the user writes it (with the unit suffix), the member it fills (SI), the unit conversion
/// (value_SI = value_as_written · Unit::to_si, done once, by the loader), its range in the written
/// unit, its doc line, and whether it is required; the struct's in-class initialisers are the defaults.
/// Nothing here knows YAML: the visitors live in sim/config/.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.hpp"
#include "core/time.hpp"

namespace magsim::schema {

/// The unit a key is written in and its conversion to SI: value_SI = value · to_si.
struct Unit {
  std::string_view text;   ///< as shown in messages and docs, e.g. "nT", "°/s", "N·m/rad" ("" = none)
  double to_si{1.0};
};

inline constexpr Unit kNoUnit{"", 1.0};

/// The accepted values of a number, in the unit it is written in. `.inf` (unlimited) is accepted
/// only where allow_infinity says so.
struct Range {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};
  bool hi_open{false};
  bool allow_infinity{false};  ///< +inf accepted even though it is no finite value in the range

  static constexpr Range Closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  static constexpr Range LeftOpen(double lo, double hi) { return {lo, hi, true, false, false}; }   ///< (lo, hi]
  static constexpr Range RightOpen(double lo, double hi) { return {lo, hi, false, true, false}; }  ///< [lo, hi)
  static constexpr Range Open(double lo, double hi) { return {lo, hi, true, true, false}; }
  /// Any finite number.
  static constexpr Range Finite() { return {}; }
  /// > 0, or .inf for "no limit".
  static constexpr Range PositiveOrUnlimited() {
    return {0.0, std::numeric_limits<double>::infinity(), true, false, true};
  }

  bool Contains(double v) const;
  /// "within [0, 1e5] nT", "> 0 N·m (.inf = no limit)", "finite".
  std::string Text(std::string_view unit) const;
};

/// A short number for messages and docs: at most 6 significant digits, exponent for large/small.
std::string NumberText(double v);

// ---------------------------------------------------------------------------------------------------
// Field descriptors. Each is a small value built in Describe() with chained setters; the visitors
// overload on the descriptor type. Pointers point into the struct being described.

template <class Self>
struct FieldBase {
  std::string_view key;
  std::string_view doc;
  std::string_view rule;     ///< replaces the generated rule text in messages and docs when given
  std::string_view missing; ///< replaces "is required" when a required key is absent
  bool required{false};
  bool* given{nullptr};      ///< set to whether the key was present (loader); echoes write it only if true
  Self& Doc(std::string_view d) { doc = d; return self(); }
  Self& Rule(std::string_view r) { rule = r; return self(); }
  Self& Required() { required = true; return self(); }
  /// Required, with this rule when absent (e.g. "an allocation loop needs its on-board field model").
  Self& Required(std::string_view when_missing) { required = true; missing = when_missing; return self(); }
  /// The key may be absent; *flag records whether it was given, and the echoes write it only then
  /// (for alternatives such as semi_major_axis_km / altitude_km).
  Self& Given(bool* flag) { given = flag; return self(); }
  Self& self() { return static_cast<Self&>(*this); }
};

/// The members of a number field (value, unit, range), shared by the kinds of number fields; the
/// setters return the derived descriptor so that chaining keeps its type.
template <class Self>
struct NumberBase : FieldBase<Self> {
  double* value{nullptr};    ///< [SI]
  schema::Unit unit{kNoUnit};
  schema::Range range{};
  Self& Unit(schema::Unit u) { unit = u; return this->self(); }
  Self& In(schema::Range r) { range = r; return this->self(); }
};

/// A descriptor of kind F for `key`, pointing at `value` (what every factory below starts from).
template <class F, class T>
F MakeField(std::string_view key, T& value) {
  F f;
  f.key = key;
  f.value = &value;
  return f;
}

struct NumberField : NumberBase<NumberField> {};
inline NumberField Number(std::string_view key, double& value) { return MakeField<NumberField>(key, value); }

/// Three numbers, each in `range`.
template <class Self>
struct Vector3Base : FieldBase<Self> {
  std::array<double, 3>* value{nullptr};  ///< [SI]
  schema::Unit unit{kNoUnit};
  schema::Range range{};
  Self& Unit(schema::Unit u) { unit = u; return this->self(); }
  Self& In(schema::Range r) { range = r; return this->self(); }
};
struct Vector3Field : Vector3Base<Vector3Field> {};
inline Vector3Field Vector3(std::string_view key, std::array<double, 3>& value) { return MakeField<Vector3Field>(key, value); }

/// One number for all three entries, or a list of three (e.g. a per-rod limit).
struct NumberOrVector3Field : Vector3Base<NumberOrVector3Field> {};
inline NumberOrVector3Field NumberOrVector3(std::string_view key, std::array<double, 3>& value) { return MakeField<NumberOrVector3Field>(key, value); }

/// A 3×3 matrix, row-major, written as three rows or as its diagonal (three numbers).
struct Matrix3Field : FieldBase<Matrix3Field> {
  std::array<double, 9>* value{nullptr};
  schema::Unit unit{kNoUnit};
  schema::Range range{};
  Matrix3Field& Unit(schema::Unit u) { unit = u; return *this; }
  Matrix3Field& In(schema::Range r) { range = r; return *this; }
};
inline Matrix3Field Matrix3(std::string_view key, std::array<double, 9>& value) { return MakeField<Matrix3Field>(key, value); }

struct IntegerField : FieldBase<IntegerField> {
  int* value{nullptr};
  long long lo{std::numeric_limits<int>::min()};
  long long hi{std::numeric_limits<int>::max()};
  IntegerField& In(long long l, long long h) { lo = l; hi = h; return *this; }
};
inline IntegerField Integer(std::string_view key, int& value) { return MakeField<IntegerField>(key, value); }

/// A whole number 0 … 2⁶⁴ − 1 written in decimal digits (seeds).
struct Unsigned64Field : FieldBase<Unsigned64Field> {
  std::uint64_t* value{nullptr};
};
inline Unsigned64Field Unsigned64(std::string_view key, std::uint64_t& value) { return MakeField<Unsigned64Field>(key, value); }

struct BoolField : FieldBase<BoolField> {
  bool* value{nullptr};
};
inline BoolField Bool(std::string_view key, bool& value) { return MakeField<BoolField>(key, value); }

struct StringField : FieldBase<StringField> {
  std::string* value{nullptr};
  bool word{false};          ///< letters, digits, _ or - only (it becomes part of a file name or a CSV cell)
  bool path{false};          ///< a file path, relative to the configuration file's folder
  StringField& Word() { word = true; return *this; }
  StringField& Path() { path = true; return *this; }
};
inline StringField String(std::string_view key, std::string& value) { return MakeField<StringField>(key, value); }

/// A list of exactly `count` strings (the two lines of a TLE).
struct StringsField : FieldBase<StringsField> {
  std::vector<std::string>* value{nullptr};
  std::size_t count{0};
};
inline StringsField Strings(std::string_view key, std::vector<std::string>& value, std::size_t count) {
  StringsField f = MakeField<StringsField>(key, value);
  f.count = count;
  return f;
}

/// A UTC ISO-8601 time; `text` keeps it as written (the echoes write it back unchanged).
struct TimeField : FieldBase<TimeField> {
  UtcTime* value{nullptr};
  std::string* text{nullptr};
};
inline TimeField Time(std::string_view key, UtcTime& value, std::string& text) {
  TimeField f = MakeField<TimeField>(key, value);
  f.text = &text;
  return f;
}

/// Body axes as a list of x, y, z (each at most once, at least one).
struct AxesField : FieldBase<AxesField> {
  std::array<bool, 3>* value{nullptr};
};
inline AxesField Axes(std::string_view key, std::array<bool, 3>& value) { return MakeField<AxesField>(key, value); }

/// One of the names of an enum's table (core/enum_names.hpp).
template <class E>
struct EnumField : FieldBase<EnumField<E>> {
  E* value{nullptr};
  std::span<const EnumName<E>> names;
};
template <class E, std::size_t N>
EnumField<E> Enum(std::string_view key, E& value, const std::array<EnumName<E>, N>& names) {
  EnumField<E> f = MakeField<EnumField<E>>(key, value);
  f.names = names;
  return f;
}

/// One entry of a registry table (an array of structs with a `name` and a `doc`): explicit tables
/// of sensors, estimators, laws, allocation methods and disturbances (no self-registering statics).
template <class Entry>
struct ChoiceField : FieldBase<ChoiceField<Entry>> {
  const Entry** value{nullptr};
  std::span<const Entry> table;
};
template <class Entry, std::size_t N>
ChoiceField<Entry> Choice(std::string_view key, const Entry*& value, const std::array<Entry, N>& table) {
  ChoiceField<Entry> f = MakeField<ChoiceField<Entry>>(key, value);
  f.table = table;
  return f;
}

/// A number or one keyword (bdot.gain: a number or avanzini_giulietti).
struct NumberOrKeywordField : NumberBase<NumberOrKeywordField> {
  std::string_view keyword;
  bool* is_keyword{nullptr};
};
inline NumberOrKeywordField NumberOrKeyword(std::string_view key, double& value, std::string_view keyword,
                                            bool& is_keyword) {
  NumberOrKeywordField f = MakeField<NumberOrKeywordField>(key, value);
  f.keyword = keyword;
  f.is_keyword = &is_keyword;
  return f;
}

/// A nested section described by T::Describe.
template <class T>
struct SectionField : FieldBase<SectionField<T>> {
  T* value{nullptr};
};
template <class T>
SectionField<T> Section(std::string_view key, T& value) {
  return MakeField<SectionField<T>>(key, value);
}

/// A section that may be absent: absent leaves the optional empty, and the echoes write it only when
/// it holds a value.
template <class T>
struct OptionalSectionField : FieldBase<OptionalSectionField<T>> {
  std::optional<T>* value{nullptr};
};
template <class T>
OptionalSectionField<T> OptionalSection(std::string_view key, std::optional<T>& value) {
  return MakeField<OptionalSectionField<T>>(key, value);
}

/// A list of sections, each described by T::Describe; at least min_size entries when given.
template <class T>
struct ListField : FieldBase<ListField<T>> {
  std::vector<T>* value{nullptr};
  std::size_t min_size{0};
  ListField& MinSize(std::size_t n) { min_size = n; return *this; }
};
template <class T>
ListField<T> List(std::string_view key, std::vector<T>& value) {
  return MakeField<ListField<T>>(key, value);
}

// ---------------------------------------------------------------------------------------------------

/// The descriptor kinds a visitor handles with a plain member function (the templated kinds — Enum,
/// Choice, Section, OptionalSection, List — are member templates). Each visitor declares its
/// handlers with MAGSIM_SCHEMA_SIMPLE_FIELDS(MAGSIM_SCHEMA_DECLARE_VISIT), so that a new kind is one
/// line here and a compile error in every visitor that does not handle it yet.
#define MAGSIM_SCHEMA_SIMPLE_FIELDS(X)                                                                          \
  X(NumberField) X(Vector3Field) X(NumberOrVector3Field) X(Matrix3Field) X(IntegerField) X(Unsigned64Field) \
  X(BoolField) X(StringField) X(StringsField) X(TimeField) X(AxesField) X(NumberOrKeywordField)
#define MAGSIM_SCHEMA_DECLARE_VISIT(Kind) void operator()(const ::magsim::schema::Kind& f);

/// Where cross-key rules report a broken rule. Keys are relative to the section the checker is bound
/// to and may be dotted or indexed ("model.degree", "loops[1].name"). The YAML loader's checker turns
/// them into `file:line:column: key.path = value: rule` and throws InputError.
class Checker {
 public:
  virtual ~Checker() = default;
  [[noreturn]] virtual void Fail(std::string_view key, std::string_view rule) const = 0;
  void Require(bool ok, std::string_view key, std::string_view rule) const {
    if (!ok) Fail(key, rule);
  }
};

}  // namespace magsim::schema
