#pragma once
/// The YAML reader of core/schema.hpp descriptions: fills a configuration struct from a YAML section
/// through the strict reader (sim/io/yaml_reader.hpp), converting each value to SI once and checking
/// it against its range. Per section, after its fields: keys that no field read are rejected
/// (naming the case they belong to when they are another case's), then the struct's Validate(checker)
/// runs, if it has one. Every error is an InputError `file:line:column: key.path = value: rule`
/// (or `--set KEY=VALUE: …` for an overridden key).
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/schema.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim::config {

/// A Checker that reports at keys of one YAML section.
class YamlChecker final : public schema::Checker {
 public:
  explicit YamlChecker(const YamlReader& section) : section_(section) {}
  [[noreturn]] void Fail(std::string_view key, std::string_view rule) const override {
    section_.FailAt(std::string(key), std::string(rule));
  }

 private:
  const YamlReader& section_;
};

class YamlLoader {
 public:
  /// `base_dir`: the folder relative paths (StringField::Path) are taken from — the configuration
  /// file's folder.
  YamlLoader(YamlReader section, std::filesystem::path base_dir)
      : readers_{std::move(section)}, base_dir_(std::move(base_dir)) {}

  /// Reads `value` from the section: its Describe, unknown keys, then its Validate.
  template <class T>
  void Load(T& value) {
    value.Describe(*this);
    Finish(value);
  }

  MAGSIM_SCHEMA_SIMPLE_FIELDS(MAGSIM_SCHEMA_DECLARE_VISIT)

  template <class E>
  void operator()(const schema::EnumField<E>& f) {
    if (Skip(f)) return;
    std::vector<std::string> words;
    for (const auto& n : f.names) words.emplace_back(n.name);
    const std::string word = reader().Choice(std::string(f.key), std::string(NameOf(*f.value, f.names)), words);
    *f.value = *ValueNamed(word, f.names);
  }

  template <class Entry>
  void operator()(const schema::ChoiceField<Entry>& f) {
    if (Skip(f)) return;
    std::vector<std::string> words;
    for (const Entry& e : f.table) words.emplace_back(e.name);
    const std::string word = reader().Choice(std::string(f.key), std::string((*f.value)->name), words);
    for (const Entry& e : f.table) {
      if (e.name == word) *f.value = &e;
    }
  }

  template <class T>
  void operator()(const schema::SectionField<T>& f) {
    if (Skip(f)) return;
    YamlLoader sub(reader().Section(std::string(f.key)), base_dir_);
    sub.Load(*f.value);
  }

  template <class T>
  void operator()(const schema::OptionalSectionField<T>& f) {
    if (Skip(f)) return;
    if (!reader().Has(std::string(f.key))) {
      reader().Section(std::string(f.key));  // consumes an empty `key:` too
      f.value->reset();
      return;
    }
    f.value->emplace();
    YamlLoader sub(reader().Section(std::string(f.key)), base_dir_);
    sub.Load(**f.value);
  }

  template <class T>
  void operator()(const schema::ListField<T>& f) {
    if (Skip(f)) return;
    const std::string key(f.key);
    if (f.min_size > 0 && !reader().Has(key)) {
      reader().Fail(key, f.rule.empty() ? "is required" : std::string(f.rule));
    }
    std::vector<YamlReader> elements = reader().List(key);
    if (reader().Has(key) && elements.size() < f.min_size) {
      reader().Fail(key, f.rule.empty() ? "needs at least " + std::to_string(f.min_size) + " entries" : std::string(f.rule));
    }
    f.value->clear();
    for (YamlReader& element : elements) {
      T item{};
      YamlLoader sub(std::move(element), base_dir_);
      sub.Load(item);
      f.value->push_back(std::move(item));
    }
  }

  /// Fields of one case: read when `active`; otherwise only remembered, so that a key of another
  /// case is reported as "is used only with <label>".
  template <class Body>
  void When(bool active, std::string_view label, Body&& body) {
    if (active) {
      body();
      return;
    }
    const std::string_view outer = inactive_label_;
    inactive_label_ = label;
    body();
    inactive_label_ = outer;
  }

  /// A sub-section of the same struct (e.g. `rods:` inside the actuator limits).
  template <class Body>
  void Group(std::string_view key, std::string_view /*doc*/, Body&& body) {
    if (!inactive_label_.empty()) {
      Remember(key);
      return;
    }
    readers_.push_back(reader().Section(std::string(key)));
    std::map<std::string, std::string> outer_inactive;
    outer_inactive.swap(inactive_);
    body();
    reader().RejectUnknownKeys(inactive_);
    inactive_.swap(outer_inactive);
    readers_.pop_back();
  }

  /// The section being read (for Validate's checker and for rules the fields cannot state).
  YamlReader& reader() { return readers_.back(); }

 private:
  template <class T>
  void Finish(const T& value) {
    reader().RejectUnknownKeys(inactive_);
    if constexpr (requires(const YamlChecker& c) { value.Validate(c); }) {
      const YamlChecker checker(reader());
      value.Validate(checker);
    }
  }

  // True (and the key remembered) inside an inactive case; also applies `required` and `given`.
  template <class F>
  bool Skip(const F& f) {
    if (!inactive_label_.empty()) {
      Remember(f.key);
      return true;
    }
    const bool present = reader().Has(std::string(f.key));
    if (f.given) *f.given = present;
    if (f.required && !present) reader().Fail(std::string(f.key), f.missing.empty() ? "is required" : std::string(f.missing));
    return false;
  }
  void Remember(std::string_view key) { inactive_.emplace(std::string(key), std::string(inactive_label_)); }
  /// True (the key marked as read) when the key is absent or null.
  bool MarkAbsent(const std::string& key);
  void CheckRange(const std::string& key, double v, const schema::Range& range, const schema::Unit& unit,
                  std::string_view rule, bool list);

  std::vector<YamlReader> readers_;  ///< the section, then the open groups
  std::filesystem::path base_dir_;
  std::string_view inactive_label_;
  std::map<std::string, std::string> inactive_;  ///< keys of inactive cases → their label
};

}  // namespace magsim::config
