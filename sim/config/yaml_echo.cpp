#include "yaml_echo.hpp"

#include <cstdio>

#include "sim/config/written_number.hpp"
#include "sim/io/general_format.hpp"

namespace magsim::config {
namespace {

std::string List(const std::vector<std::string>& items) {
  std::string text = "[";
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  return text + "]";
}

std::string Numbers(const double* values, std::size_t n, double to_si) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < n; ++i) items.push_back(WrittenNumber(values[i], to_si));
  return List(items);
}

}  // namespace

std::string QuotedYaml(std::string_view text) {
  std::string q = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20 || c == 0x7F) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02X", c);
      q += escape;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

void YamlEcho::Scalar(std::string_view key, const std::string& text) { lines_.push_back(std::string(key) + ": " + text); }

void YamlEcho::Section(std::string_view key, const std::vector<std::string>& lines) {
  if (lines.empty()) {
    lines_.push_back(std::string(key) + ": {}");
    return;
  }
  lines_.push_back(std::string(key) + ":");
  for (const std::string& line : lines) lines_.push_back("  " + line);
}

void YamlEcho::ListOfSections(std::string_view key, const std::vector<std::string>& items) {
  if (items.empty()) {
    lines_.push_back(std::string(key) + ": []");
    return;
  }
  lines_.push_back(std::string(key) + ":");
  for (const std::string& item : items) {
    std::size_t start = 0;
    bool first = true;
    while (start < item.size()) {
      const std::size_t end = item.find('\n', start);
      const std::string line = item.substr(start, end - start);
      lines_.push_back((first ? "  - " : "    ") + line);
      first = false;
      if (end == std::string::npos) break;
      start = end + 1;
    }
    if (first) lines_.push_back("  - {}");
  }
}

std::string YamlEcho::Text() const {
  std::string text;
  for (const std::string& line : lines_) text += line + "\n";
  return text;
}

void YamlEcho::operator()(const schema::NumberField& f) {
  if (Skip(f)) return;
  Scalar(f.key, WrittenNumber(*f.value, f.unit.to_si));
}
void YamlEcho::operator()(const schema::Vector3Field& f) {
  if (Skip(f)) return;
  Scalar(f.key, Numbers(f.value->data(), 3, f.unit.to_si));
}
void YamlEcho::operator()(const schema::NumberOrVector3Field& f) {
  if (Skip(f)) return;
  const auto& v = *f.value;
  if (v[0] == v[1] && v[1] == v[2]) {
    Scalar(f.key, WrittenNumber(v[0], f.unit.to_si));
  } else {
    Scalar(f.key, Numbers(v.data(), 3, f.unit.to_si));
  }
}
void YamlEcho::operator()(const schema::Matrix3Field& f) {
  if (Skip(f)) return;
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < 3; ++i) rows.push_back(Numbers(f.value->data() + 3 * i, 3, f.unit.to_si));
  Scalar(f.key, List(rows));
}
void YamlEcho::operator()(const schema::IntegerField& f) {
  if (Skip(f)) return;
  Scalar(f.key, std::to_string(*f.value));
}
void YamlEcho::operator()(const schema::Unsigned64Field& f) {
  if (Skip(f)) return;
  Scalar(f.key, std::to_string(*f.value));
}
void YamlEcho::operator()(const schema::BoolField& f) {
  if (Skip(f)) return;
  Scalar(f.key, *f.value ? "true" : "false");
}
void YamlEcho::operator()(const schema::StringField& f) {
  if (Skip(f)) return;
  Scalar(f.key, QuotedYaml(*f.value));
}
void YamlEcho::operator()(const schema::StringsField& f) {
  if (Skip(f)) return;
  std::vector<std::string> items;
  for (const std::string& s : *f.value) items.push_back(QuotedYaml(s));
  Scalar(f.key, List(items));
}
void YamlEcho::operator()(const schema::TimeField& f) {
  if (Skip(f)) return;
  Scalar(f.key, QuotedYaml(*f.text));
}
void YamlEcho::operator()(const schema::AxesField& f) {
  if (Skip(f)) return;
  std::vector<std::string> axes;
  for (std::size_t i = 0; i < 3; ++i) {
    if ((*f.value)[i]) axes.push_back(std::string(1, static_cast<char>('x' + i)));
  }
  Scalar(f.key, List(axes));
}
void YamlEcho::operator()(const schema::NumberOrKeywordField& f) {
  if (Skip(f)) return;
  Scalar(f.key, *f.is_keyword ? std::string(f.keyword) : WrittenNumber(*f.value, f.unit.to_si));
}

}  // namespace magsim::config
