#pragma once
/// The resolved configuration written back as YAML from the same core/schema.hpp description the
/// loader reads: every key of the active cases, defaults included, in the written units (numbers
/// by WrittenNumber, so reading the echo gives bit-identical SI values). A run writes it as
/// OUT/scenario.yaml, and `magsim run OUT/scenario.yaml` reproduces OUT's logs byte for byte.
/// Keys marked Given(&flag) are written only when they were given (alternatives such as
/// semi_major_axis_km / altitude_km); optional sections only when present.
#include <string>
#include <string_view>
#include <vector>

#include "core/schema.hpp"

namespace magsim::config {

class YamlEcho {
 public:
  /// The echo of `value`'s fields as YAML lines (no trailing document marker).
  template <class T>
  static std::string Of(T& value) {
    YamlEcho echo;
    value.Describe(echo);
    return echo.Text();
  }

  MAGSIM_SCHEMA_SIMPLE_FIELDS(MAGSIM_SCHEMA_DECLARE_VISIT)

  template <class E>
  void operator()(const schema::EnumField<E>& f) {
    if (Skip(f)) return;
    Scalar(f.key, std::string(NameOf(*f.value, f.names)));
  }
  template <class Entry>
  void operator()(const schema::ChoiceField<Entry>& f) {
    if (Skip(f)) return;
    Scalar(f.key, std::string((*f.value)->name));
  }
  template <class T>
  void operator()(const schema::SectionField<T>& f) {
    if (Skip(f)) return;
    Nested(f.key, [&](YamlEcho& sub) { f.value->Describe(sub); });
  }
  template <class T>
  void operator()(const schema::OptionalSectionField<T>& f) {
    if (Skip(f) || !f.value->has_value()) return;
    Nested(f.key, [&](YamlEcho& sub) { (*f.value)->Describe(sub); });
  }
  template <class T>
  void operator()(const schema::ListField<T>& f) {
    if (Skip(f)) return;
    std::vector<std::string> items;
    for (T& item : *f.value) {
      YamlEcho sub;
      item.Describe(sub);
      items.push_back(sub.Text());
    }
    ListOfSections(f.key, items);
  }
  template <class Body>
  void When(bool active, std::string_view /*label*/, Body&& body) {
    if (active) body();
  }
  template <class Body>
  void Group(std::string_view key, std::string_view /*doc*/, Body&& body) {
    std::vector<std::string> outer;
    outer.swap(lines_);
    body();  // writes the group's keys into lines_
    std::vector<std::string> group;
    group.swap(lines_);
    lines_.swap(outer);
    Section(key, group);
  }

  std::string Text() const;

 private:
  template <class F>
  bool Skip(const F& f) const {
    return f.given && !*f.given;
  }
  template <class Fill>
  void Nested(std::string_view key, Fill&& fill) {
    YamlEcho sub;
    fill(sub);
    Section(key, sub.lines_);
  }
  void Scalar(std::string_view key, const std::string& text);
  void Section(std::string_view key, const std::vector<std::string>& lines);
  void ListOfSections(std::string_view key, const std::vector<std::string>& items);

  std::vector<std::string> lines_;  ///< this level's lines, unindented
};

/// A YAML double-quoted string.
std::string QuotedYaml(std::string_view text);

}  // namespace magsim::config
