#pragma once
/// The configuration reference (docs/configuration.md) from the same core/schema.hpp description the
/// loader reads: one table row per key with its default, its accepted values (range and unit, or the
/// rule) and its doc line; keys of a case (`When`) say which. The CTest case `configuration_doc`
/// fails when the committed file differs from what the binary generates
/// (`magsim config-reference > docs/configuration.md` updates it).
#include <string>
#include <string_view>
#include <vector>

#include "core/schema.hpp"

namespace magsim::config {

class MarkdownDoc {
 public:
  struct Row {
    std::string key;        ///< dotted path; list elements as `loops[].name`
    std::string default_text;
    std::string accepted;
    std::string doc;
  };

  /// The rows of a default-constructed T, every case included.
  template <class T>
  static std::vector<Row> RowsOf() {
    T value{};
    MarkdownDoc doc;
    value.Describe(doc);
    return doc.rows_;
  }
  /// A Markdown table of `rows`.
  static std::string Table(const std::vector<Row>& rows);

  MAGSIM_SCHEMA_SIMPLE_FIELDS(MAGSIM_SCHEMA_DECLARE_VISIT)

  template <class E>
  void operator()(const schema::EnumField<E>& f) {
    Add(f, std::string(NameOf(*f.value, f.names)), "one of " + Words(f.names));
  }
  template <class Entry>
  void operator()(const schema::ChoiceField<Entry>& f) {
    std::string accepted;
    for (const Entry& e : f.table) {
      accepted += (accepted.empty() ? "`" : "; `") + std::string(e.name) + "`" + (e.doc.empty() ? "" : ": " + std::string(e.doc));
    }
    Add(f, std::string((*f.value)->name), "one of " + accepted);
  }
  template <class T>
  void operator()(const schema::SectionField<T>& f) {
    Nested(std::string(f.key) + ".", *f.value);
  }
  template <class T>
  void operator()(const schema::OptionalSectionField<T>& f) {
    T value{};
    if (!f.doc.empty()) Add(f, "absent", "a section", std::string(f.doc));
    Nested(std::string(f.key) + ".", value);
  }
  template <class T>
  void operator()(const schema::ListField<T>& f) {
    T value{};
    Add(f, f.min_size > 0 ? "required" : "empty", "a list of sections", std::string(f.doc));
    Nested(std::string(f.key) + "[].", value);
  }
  template <class Body>
  void When(bool /*active*/, std::string_view label, Body&& body) {
    conditions_.emplace_back(label);
    body();
    conditions_.pop_back();
  }
  template <class Body>
  void Group(std::string_view key, std::string_view /*doc*/, Body&& body) {
    const std::string outer = prefix_;
    prefix_ += std::string(key) + ".";
    body();
    prefix_ = outer;
  }

 private:
  template <class T>
  void Nested(const std::string& key_dot, T& value) {
    const std::string outer = prefix_;
    prefix_ += key_dot;
    value.Describe(*this);
    prefix_ = outer;
  }
  template <class E>
  static std::string Words(std::span<const EnumName<E>> names) {
    std::string words;
    for (std::size_t i = 0; i < names.size(); ++i) words += (i ? ", `" : "`") + std::string(names[i].name) + "`";
    return words;
  }
  template <class F>
  void Add(const F& f, std::string default_text, std::string accepted, std::string doc = {}) {
    if (doc.empty()) doc = std::string(f.doc);
    if (!f.rule.empty()) accepted = std::string(f.rule);
    if (f.required) default_text = "required";
    if (f.given) default_text = "—";
    AddRow(std::string(f.key), std::move(default_text), std::move(accepted), std::move(doc));
  }
  void AddRow(const std::string& key, std::string default_text, std::string accepted, std::string doc);

  std::vector<Row> rows_;
  std::string prefix_;
  std::vector<std::string> conditions_;
};

}  // namespace magsim::config
