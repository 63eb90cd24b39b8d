#pragma once
/// The resolved configuration as a JSON object, from the same core/schema.hpp description as the
/// YAML loader and echo: the `scenario` member of summary.json and of `magsim run --check` has the
/// reader's keys and units, so a result says exactly what was run. Numbers are the written values
/// (30, not 29.999999999999996); `.inf` becomes null, as JSON has no infinity; seeds are strings
/// (JSON readers keep only 53 bits of a number).
#include <string>
#include <string_view>

#include "core/schema.hpp"
#include "sim/io/json_writer.hpp"

namespace magsim::config {

class JsonEcho {
 public:
  explicit JsonEcho(JsonWriter& j) : j_(j) {}

  /// Writes `value`'s fields as members of the object that is open in `j`.
  template <class T>
  static void Members(JsonWriter& j, T& value) {
    JsonEcho echo(j);
    value.Describe(echo);
  }

  MAGSIM_SCHEMA_SIMPLE_FIELDS(MAGSIM_SCHEMA_DECLARE_VISIT)

  template <class E>
  void operator()(const schema::EnumField<E>& f) {
    if (Skip(f)) return;
    j_.String(std::string(f.key), std::string(NameOf(*f.value, f.names)));
  }
  template <class Entry>
  void operator()(const schema::ChoiceField<Entry>& f) {
    if (Skip(f)) return;
    j_.String(std::string(f.key), std::string((*f.value)->name));
  }
  template <class T>
  void operator()(const schema::SectionField<T>& f) {
    if (Skip(f)) return;
    j_.BeginObject(std::string(f.key));
    f.value->Describe(*this);
    j_.EndObject();
  }
  template <class T>
  void operator()(const schema::OptionalSectionField<T>& f) {
    if (Skip(f) || !f.value->has_value()) return;
    j_.BeginObject(std::string(f.key));
    (*f.value)->Describe(*this);
    j_.EndObject();
  }
  template <class T>
  void operator()(const schema::ListField<T>& f) {
    if (Skip(f)) return;
    j_.BeginArray(std::string(f.key));
    for (T& item : *f.value) {
      j_.BeginObject();
      item.Describe(*this);
      j_.EndObject();
    }
    j_.EndArray();
  }
  template <class Body>
  void When(bool active, std::string_view /*label*/, Body&& body) {
    if (active) body();
  }
  template <class Body>
  void Group(std::string_view key, std::string_view /*doc*/, Body&& body) {
    j_.BeginObject(std::string(key));
    body();
    j_.EndObject();
  }

 private:
  template <class F>
  bool Skip(const F& f) const {
    return f.given && !*f.given;
  }
  JsonWriter& j_;
};

}  // namespace magsim::config
