#include "json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "sim/io/general_format.hpp"

namespace magsim {

std::string JsonWriter::Quote(const std::string& s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': q += "\\\""; break;
      case '\\': q += "\\\\"; break;
      case '\n': q += "\\n"; break;
      case '\t': q += "\\t"; break;
      case '\r': q += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          q += buf;
        } else {
          q += static_cast<char>(c);
        }
    }
  }
  return q + "\"";
}

void JsonWriter::Indent() { out_ << '\n' << std::string(2 * (first_.size() - 1), ' '); }

void JsonWriter::Key(const std::string& key) {
  if (first_.size() > 1 || !first_.back()) {
    if (!first_.back()) out_ << ',';
    Indent();
  }
  first_.back() = false;
  if (!key.empty()) out_ << Quote(key) << ": ";
}

JsonWriter& JsonWriter::BeginObject(const std::string& key) {
  Key(key);
  out_ << '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::Close(char bracket) {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) Indent();
  out_ << bracket;
  return *this;
}

JsonWriter& JsonWriter::EndObject() { return Close('}'); }

JsonWriter& JsonWriter::BeginArray(const std::string& key) {
  Key(key);
  out_ << '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndArray() { return Close(']'); }

JsonWriter& JsonWriter::Number(const std::string& key, double value) {
  Key(key);
  out_ << (std::isfinite(value) ? FormatDouble(value) : "null");
  return *this;
}

JsonWriter& JsonWriter::Integer(const std::string& key, long long value) {
  Key(key);
  out_ << value;
  return *this;
}

JsonWriter& JsonWriter::Bool(const std::string& key, bool value) {
  Key(key);
  out_ << (value ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::String(const std::string& key, const std::string& value) {
  Key(key);
  out_ << Quote(value);
  return *this;
}

JsonWriter& JsonWriter::Numbers(const std::string& key, const std::vector<double>& values) {
  Key(key);
  out_ << '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    out_ << (i ? ", " : "") << (std::isfinite(values[i]) ? FormatDouble(values[i]) : "null");
  }
  out_ << ']';
  return *this;
}

}  // namespace magsim
