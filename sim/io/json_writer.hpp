#pragma once
/// A small streaming JSON writer for summaries: objects, arrays, numbers at full double precision
/// (NaN/inf written as null, which JSON requires), strings escaped.
#include <ostream>
#include <string>
#include <vector>

namespace magsim {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& BeginObject(const std::string& key = "");
  JsonWriter& EndObject();
  JsonWriter& BeginArray(const std::string& key = "");
  JsonWriter& EndArray();
  JsonWriter& Number(const std::string& key, double value);
  JsonWriter& Integer(const std::string& key, long long value);
  JsonWriter& Bool(const std::string& key, bool value);
  JsonWriter& String(const std::string& key, const std::string& value);
  JsonWriter& Numbers(const std::string& key, const std::vector<double>& values);
  /// Finishes the document with a newline.
  void End() { out_ << '\n'; }

 private:
  void Key(const std::string& key);
  JsonWriter& Close(char bracket);
  void Indent();
  static std::string Quote(const std::string& s);
  std::ostream& out_;
  std::vector<bool> first_{true};  // per open container: no element written yet
};

}  // namespace magsim
