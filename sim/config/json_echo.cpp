#include "json_echo.hpp"

#include <vector>

#include "sim/config/written_number.hpp"

namespace magsim::config {
namespace {

std::vector<double> Written(const double* values, std::size_t n, double to_si) {
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(WrittenValue(values[i], to_si));
  return out;
}

}  // namespace

void JsonEcho::operator()(const schema::NumberField& f) {
  if (Skip(f)) return;
  j_.Number(std::string(f.key), WrittenValue(*f.value, f.unit.to_si));
}
void JsonEcho::operator()(const schema::Vector3Field& f) {
  if (Skip(f)) return;
  j_.Numbers(std::string(f.key), Written(f.value->data(), 3, f.unit.to_si));
}
void JsonEcho::operator()(const schema::NumberOrVector3Field& f) {
  if (Skip(f)) return;
  j_.Numbers(std::string(f.key), Written(f.value->data(), 3, f.unit.to_si));
}
void JsonEcho::operator()(const schema::Matrix3Field& f) {
  if (Skip(f)) return;
  j_.Numbers(std::string(f.key), Written(f.value->data(), 9, f.unit.to_si));
}
void JsonEcho::operator()(const schema::IntegerField& f) {
  if (Skip(f)) return;
  j_.Integer(std::string(f.key), *f.value);
}
void JsonEcho::operator()(const schema::Unsigned64Field& f) {
  if (Skip(f)) return;
  j_.String(std::string(f.key), std::to_string(*f.value));
}
void JsonEcho::operator()(const schema::BoolField& f) {
  if (Skip(f)) return;
  j_.Bool(std::string(f.key), *f.value);
}
void JsonEcho::operator()(const schema::StringField& f) {
  if (Skip(f)) return;
  j_.String(std::string(f.key), *f.value);
}
void JsonEcho::operator()(const schema::StringsField& f) {
  if (Skip(f)) return;
  j_.BeginArray(std::string(f.key));
  for (const std::string& s : *f.value) j_.String("", s);
  j_.EndArray();
}
void JsonEcho::operator()(const schema::TimeField& f) {
  if (Skip(f)) return;
  j_.String(std::string(f.key), *f.text);
}
void JsonEcho::operator()(const schema::AxesField& f) {
  if (Skip(f)) return;
  j_.BeginArray(std::string(f.key));
  for (std::size_t i = 0; i < 3; ++i) {
    if ((*f.value)[i]) j_.String("", std::string(1, static_cast<char>('x' + i)));
  }
  j_.EndArray();
}
void JsonEcho::operator()(const schema::NumberOrKeywordField& f) {
  if (Skip(f)) return;
  if (*f.is_keyword) {
    j_.String(std::string(f.key), std::string(f.keyword));
  } else {
    j_.Number(std::string(f.key), WrittenValue(*f.value, f.unit.to_si));
  }
}

}  // namespace magsim::config
