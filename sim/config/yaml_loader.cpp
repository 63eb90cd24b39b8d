#include "yaml_loader.hpp"

#include <cmath>

#include "core/input_error.hpp"

namespace magsim::config {
namespace {

// The same key, unit, range and rule as field `f` of another number kind, pointing at `value`: a
// number-or-list and a number-or-keyword field are read through the plain kinds.
template <class To, class From, class Value>
To Retyped(const From& f, Value* value) {
  To to;
  to.key = f.key;
  to.rule = f.rule;
  to.unit = f.unit;
  to.range = f.range;
  to.value = value;
  return to;
}

}  // namespace

void YamlLoader::CheckRange(const std::string& key, double v, const schema::Range& range, const schema::Unit& unit,
                            std::string_view rule, bool list) {
  if (range.Contains(v)) return;
  if (!rule.empty()) reader().Fail(key, std::string(rule));
  reader().Fail(key, std::string(list ? "entries must be " : "must be ") + range.Text(unit.text));
}

bool YamlLoader::MarkAbsent(const std::string& key) {
  if (reader().Has(key)) return false;
  reader().Section(key);  // marks the key as read: an explicit null keeps the default
  return true;
}

void YamlLoader::operator()(const schema::NumberField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (!reader().Has(key)) {
    reader().Number(key, 0.0);  // marks the key as read (an explicit null keeps the default)
    return;
  }
  const double v = reader().Number(key, 0.0);
  CheckRange(key, v, f.range, f.unit, f.rule, false);
  *f.value = v * f.unit.to_si;
}

void YamlLoader::operator()(const schema::Vector3Field& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (MarkAbsent(key)) return;
  const std::vector<double> v = reader().NumberList(key, 3);
  for (int i = 0; i < 3; ++i) CheckRange(key, v[i], f.range, f.unit, f.rule, true);
  for (int i = 0; i < 3; ++i) (*f.value)[i] = v[i] * f.unit.to_si;
}

void YamlLoader::operator()(const schema::NumberOrVector3Field& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (!reader().IsList(key)) {
    double one = (*f.value)[0];
    (*this)(Retyped<schema::NumberField>(f, &one));
    *f.value = {one, one, one};
    return;
  }
  (*this)(Retyped<schema::Vector3Field>(f, f.value));
}

void YamlLoader::operator()(const schema::Matrix3Field& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  const std::array<double, 9> m = reader().Matrix3(key, *f.value);
  if (!reader().Has(key)) return;
  for (double v : m) CheckRange(key, v, f.range, f.unit, f.rule, true);
  for (std::size_t i = 0; i < 9; ++i) (*f.value)[i] = m[i] * f.unit.to_si;
}

void YamlLoader::operator()(const schema::IntegerField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  const int v = reader().Integer(key, *f.value);
  if (v < f.lo || v > f.hi) {
    reader().Fail(key, f.rule.empty() ? "must be an integer within [" + std::to_string(f.lo) + ", " +
                                            std::to_string(f.hi) + "]"
                                      : std::string(f.rule));
  }
  *f.value = v;
}

void YamlLoader::operator()(const schema::Unsigned64Field& f) {
  if (Skip(f)) return;
  *f.value = reader().Unsigned64(std::string(f.key), *f.value);
}

void YamlLoader::operator()(const schema::BoolField& f) {
  if (Skip(f)) return;
  *f.value = reader().Bool(std::string(f.key), *f.value);
}

void YamlLoader::operator()(const schema::StringField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  const bool present = reader().Has(key);
  std::string v = reader().String(key, *f.value);
  if (!present) return;
  if (f.word) {
    bool word = !v.empty();
    for (char ch : v) word = word && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
    // rule: what the word is used for, e.g. "it names the CSV file"
    reader().Require(word, key, "must be a non-empty word of letters, digits, _ or -" +
                                    (f.rule.empty() ? std::string() : " (" + std::string(f.rule) + ")"));
  }
  if (f.path && !v.empty()) {
    std::filesystem::path p(v);
    if (p.is_relative()) p = base_dir_ / p;
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(p, ec);
    v = (ec ? p : absolute).lexically_normal().string();
  }
  *f.value = std::move(v);
}

void YamlLoader::operator()(const schema::StringsField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (MarkAbsent(key)) return;
  *f.value = reader().Strings(key, f.count);
}

void YamlLoader::operator()(const schema::TimeField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (MarkAbsent(key)) return;
  const std::string text = reader().String(key, "");
  try {
    *f.value = ParseUtcIso8601(text, key);
  } catch (const InputError&) {
    reader().Fail(key, "expected a UTC ISO-8601 time such as 2016-01-01T00:00:00Z");
  }
  *f.text = text;
}

void YamlLoader::operator()(const schema::AxesField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  if (MarkAbsent(key)) return;
  const std::vector<std::string> axes = reader().StringList(key, {});
  reader().Require(!axes.empty(), key, "needs at least one of x, y, z");
  std::array<bool, 3> set{false, false, false};
  for (const std::string& axis : axes) {
    const std::size_t i = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : 3;
    reader().Require(i < 3, key, "each entry must be x, y or z");
    reader().Require(!set[i], key, "lists an axis twice");
    set[i] = true;
  }
  *f.value = set;
}

void YamlLoader::operator()(const schema::NumberOrKeywordField& f) {
  if (Skip(f)) return;
  const std::string key(f.key);
  *f.is_keyword = reader().IsWord(key, std::string(f.keyword));
  if (*f.is_keyword) {
    reader().String(key, "");
    return;
  }
  (*this)(Retyped<schema::NumberField>(f, f.value));
}

}  // namespace magsim::config
