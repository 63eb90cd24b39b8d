#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/yaml_document.hpp"

namespace magsim {
namespace {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) {
    const std::string tag = YamlTagText(node);
    return (tag.empty() || tag == "quoted" ? "" : tag + " ") + ClipForMessage(node.Scalar());
  }
  std::ostringstream out;
  out << YAML::Dump(node);
  std::string s = out.str();
  for (char& c : s) {
    if (c == '\n') c = ' ';
  }
  return s.size() > 60 ? ClipForMessage(s.substr(0, 57)) + "..." : ClipForMessage(s);
}

std::vector<std::string> SplitDots(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// One component of an override key: a map key and the list indices that follow it
// (`loops[1]` → {"loops", {1}}; `x[0][2]` → {"x", {0, 2}}). Throws naming the flag.
struct KeyPart {
  std::string name;
  std::vector<std::size_t> indices;
};
KeyPart ParseKeyPart(const std::string& part, const std::string& flag) {
  const auto bracket = part.find('[');
  KeyPart k{part.substr(0, bracket), {}};
  if (k.name.empty()) throw InputError("--set " + ClipForMessage(flag) + ": empty key component");
  std::size_t i = bracket;
  while (i != std::string::npos && i < part.size()) {
    const auto close = part.find(']', i);
    const std::string digits = close == std::string::npos ? "" : part.substr(i + 1, close - i - 1);
    const bool ok = part[i] == '[' && !digits.empty() && digits.size() <= 9 &&
                    digits.find_first_not_of("0123456789") == std::string::npos;
    if (!ok) {
      throw InputError("--set " + ClipForMessage(flag) + ": " + ClipForMessage(part) +
                       ": a list index is written [N] with N a whole number, e.g. loops[1].model.degree=3");
    }
    k.indices.push_back(static_cast<std::size_t>(std::stoul(digits)));
    i = close + 1;
  }
  return k;
}


// A scalar that yaml-cpp reads as a double (".inf" and ".nan" included: the callers' rules differ),
// plain or tagged !!int / !!float.
bool DecodeDouble(const YAML::Node& n, double& v) { return IsNumberScalar(n) && YAML::convert<double>::decode(n, v); }

const char* const kMatrixRule = "must be 3 numbers (the diagonal) or 3 rows of 3 numbers";

std::string LineColumn(const YAML::Mark& m) { return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1); }

void RejectDuplicateKeysAt(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) RejectDuplicateKeysAt(node[i], path + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> first;
  for (const auto& kv : node) {
    // A configuration key is a name: a list, a map or a null as a key (`[a]: 1`, `{x: 1}: 2`,
    // `~: 1`, `? : 1`) names nothing a reader could look up, so it is refused here, once for every
    // reader, rather than met later as a node that cannot be read.
    if (!kv.first.IsScalar()) {
      throw InputError(file + ":" + LineColumn(kv.first.Mark()) + ": " + (path.empty() ? "" : path + ": ") + "key " +
                       Describe(kv.first) + ": a key must be a plain text name (not a list, a map or a null)");
    }
    const std::string key = kv.first.Scalar();
    // The path is for messages only: each part clipped, so that deep paths of long keys stay short.
    const std::string key_path = path.empty() ? ClipForMessage(key) : path + "." + ClipForMessage(key);
    const auto [it, inserted] = first.emplace(key, kv.first.Mark());
    if (!inserted) {
      throw InputError(file + ":" + LineColumn(kv.first.Mark()) + ": " + ClipForMessage(key_path) +
                       ": duplicate key (first at line " + LineColumn(it->second) + "); give each key once");
    }
    RejectDuplicateKeysAt(kv.second, key_path, file);
  }
}

}  // namespace

std::string ReadConfigText(const std::string& path) { return ReadInputFile(path, kMaxConfigFileBytes, "configuration"); }

void RejectDuplicateKeys(const YAML::Node& node, const std::string& file) { RejectDuplicateKeysAt(node, "", file); }

YAML::Node ParseYamlConfiguration(const std::string& text, const std::string& name) {
  // The checked document reader (yaml_document.hpp): one document, standard tags, the node budget
  // and depth, recursive aliases refused, errors at file:line:col.
  const std::string where = ClipForMessage(name);
  YAML::Node root = ParseYamlDocument(text, where);
  RejectDuplicateKeys(root, where);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(where + ": the configuration must be a YAML map of sections");
  return root;
}

void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& set_flags, YamlSource& source) {
  for (const std::string& flag : set_flags) {
    const auto eq = flag.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--set " + ClipForMessage(flag) + ": expected KEY=VALUE with a dotted key, e.g. orbit.altitude_km=600");
    }
    const std::string key = flag.substr(0, eq);
    // The value obeys the file's rules (one document, standard tags, the node budget); its errors
    // name the flag.
    const YAML::Node value = ParseYamlDocument(flag.substr(eq + 1), "--set " + ClipForMessage(flag));
    RejectDuplicateKeys(value, "--set " + ClipForMessage(flag));
    const auto parts = SplitDots(key);
    const std::string where = "--set " + ClipForMessage(flag);
    YAML::Node cur = root;
    std::string path;  // the key so far, for messages
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const KeyPart part = ParseKeyPart(parts[i], flag);
      const bool last = i + 1 == parts.size();
      if (!path.empty()) path += '.';
      path += ClipForMessage(part.name);
      if (last && part.indices.empty()) {
        cur[part.name] = value;
        break;
      }
      YAML::Node next = cur[part.name];
      if (part.indices.empty() && (!next.IsDefined() || next.IsNull())) {
        cur[part.name] = YAML::Node(YAML::NodeType::Map);
      } else if (part.indices.empty() && !next.IsMap()) {
        throw InputError(where + ": " + path + " is not a section");
      }
      cur.reset(cur[part.name]);  // rebind the handle (plain assignment would overwrite the node)
      for (std::size_t j = 0; j < part.indices.size(); ++j) {
        const std::size_t index = part.indices[j];
        if (!cur.IsSequence()) throw InputError(where + ": " + path + " is not a list in the configuration");
        if (index >= cur.size()) {
          throw InputError(where + ": " + path + " has " + std::to_string(cur.size()) + " entries: index " +
                           std::to_string(index) + " is outside " +
                           (cur.size() == 0 ? std::string("an empty list") : "0.." + std::to_string(cur.size() - 1)));
        }
        path += '[';  // appended piecewise: "[" + to_string(…) trips a false -Wrestrict in GCC 12
        path += std::to_string(index);
        path += ']';
        if (last && j + 1 == part.indices.size()) {
          cur[index] = value;
        } else {
          cur.reset(cur[index]);
        }
      }
      if (!last && !cur.IsMap()) throw InputError(where + ": " + path + " is not a section");
    }
    source.overrides[key] = flag;
  }
}

YAML::Node LoadYamlWithOverrides(const std::string& path, const std::vector<std::string>& set_flags,
                                 YamlSource& source) {
  source.file = ClipForMessage(path);
  YAML::Node root = ParseYamlConfiguration(ReadConfigText(path), path);
  ApplyOverrides(root, set_flags, source);
  return root;
}

YamlReader::YamlReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source,
                       YAML::Mark enclosing)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)), enclosing_(enclosing) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw InputError(Location("", node_) + ": " + (path_.empty() ? "document" : ClipForMessage(path_)) + " = " + Describe(node_) +
                     ": must be a map of keys");
  }
}

std::string YamlReader::Location(const std::string& key, const YAML::Node& node) const {
  // An overridden key (or a section or list containing it) reports the flag.
  const std::string full = KeyPath(key);
  for (const auto& [k, flag] : source_->overrides) {
    if (k == full || full.rfind(k + ".", 0) == 0 || full.rfind(k + "[", 0) == 0) return "--set " + ClipForMessage(flag);
  }
  YAML::Mark mark = YAML::Mark::null_mark();
  if (node.IsDefined()) {
    mark = node.Mark();
  } else if (node_.IsDefined()) {
    mark = node_.Mark();
  } else {
    mark = enclosing_;
  }
  if (mark.is_null() || mark.line < 0) return source_->file;
  return source_->file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YamlReader::YamlReader(AnyNode, YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

void YamlReader::FailHere(const std::string& rule) const {
  throw InputError(Location("", node_) + ": " + (path_.empty() ? "document" : ClipForMessage(path_)) + " = " +
                   Describe(node_) + ": " + rule);
}

void YamlReader::Fail(const std::string& key, const std::string& rule) const {
  const YAML::Node child = key.empty() ? YAML::Node(YAML::NodeType::Undefined) : Lookup(key);
  throw InputError(Location(key, child) + ": " + ClipForMessage(KeyPath(key)) + " = " + Describe(child) + ": " + rule);
}

bool YamlReader::Has(const std::string& key) const {
  const YAML::Node n = Lookup(key);
  return n.IsDefined() && !n.IsNull();
}

YAML::Node YamlReader::Lookup(const std::string& key) const {
  // Const access never inserts keys; a missing key gives a plain undefined node (yaml-cpp's own
  // "zombie" node for a missing key throws on most calls).
  const YAML::Node& self = node_;
  if (!self.IsDefined() || !self.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node n = self[key];
  return n.IsDefined() ? n : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node YamlReader::Child(const std::string& key) {
  used_.insert(key);
  return Lookup(key);
}

double YamlReader::Number(const std::string& key, double fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v = 0.0;
  if (!DecodeDouble(n, v) || std::isnan(v)) Fail(key, "must be a number" + YamlTypeNote(n, IsNumberScalar));
  return v;
}

double YamlReader::RequiredNumber(const std::string& key) {
  if (!Has(key)) Fail(key, "is required");
  return Number(key, 0.0);
}

int YamlReader::Integer(const std::string& key, int fallback) {
  const double v = Number(key, fallback);
  if (v != std::floor(v) || std::fabs(v) > 2e9) Fail(key, "must be an integer");
  return static_cast<int>(v);
}

bool YamlReader::Bool(const std::string& key, bool fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  bool v = false;
  if (!IsBoolScalar(n) || !YAML::convert<bool>::decode(n, v)) Fail(key, "must be true or false" + YamlTypeNote(n, IsBoolScalar));
  return v;
}

std::uint64_t YamlReader::Unsigned64(const std::string& key, std::uint64_t fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const std::string t = IsNumberScalar(n) ? n.Scalar() : std::string();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || ec != std::errc() ||
      end != t.data() + t.size()) {
    Fail(key, "must be a whole number in [0, 18446744073709551615]" + YamlTypeNote(n, IsNumberScalar));
  }
  return v;
}
bool YamlReader::IsList(const std::string& key) const {
  const YAML::Node n = Lookup(key);
  return n.IsDefined() && n.IsSequence();
}
std::vector<std::string> YamlReader::StringList(const std::string& key, const std::vector<std::string>& fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence()) Fail(key, "must be a list of strings");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!IsTextScalar(n[i])) Fail(key, "must be a list of strings" + YamlTypeNote(n[i], IsTextScalar));
    v.push_back(n[i].Scalar());
  }
  return v;
}
std::vector<std::string> YamlReader::NumberTexts(const std::string& key, const std::string& rule) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return {};
  if (!n.IsSequence()) Fail(key, rule);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!IsNumberScalar(n[i])) Fail(key, rule + YamlTypeNote(n[i], IsNumberScalar));
    v.push_back(n[i].Scalar());
  }
  return v;
}
std::string YamlReader::String(const std::string& key, const std::string& fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!IsTextScalar(n)) Fail(key, "must be a string" + YamlTypeNote(n, IsTextScalar));
  return n.Scalar();
}

std::vector<std::string> YamlReader::Strings(const std::string& key, std::size_t count) {
  const YAML::Node n = Child(key);
  if (!n.IsSequence() || n.size() != count) Fail(key, "must be a list of " + std::to_string(count) + " strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (!IsTextScalar(n[i])) Fail(key, "must be a list of " + std::to_string(count) + " strings" + YamlTypeNote(n[i], IsTextScalar));
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::string YamlReader::RequiredString(const std::string& key) {
  if (!Has(key)) Fail(key, "is required");
  return String(key, "");
}

std::string YamlReader::RequiredWord(const std::string& key, const std::string& use) {
  const std::string v = RequiredString(key);
  bool word = !v.empty();
  for (char ch : v) word = word && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-');
  Require(word, key, "must be a non-empty word of letters, digits, _ or - (" + use + ")");
  return v;
}

std::string YamlReader::Choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) {
  const std::string v = String(key, fallback);
  for (const auto& c : choices) {
    if (v == c) return v;
  }
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + choices[i];
  Fail(key, "must be one of " + list);
}

std::array<double, 3> YamlReader::Vector3(const std::string& key, const std::array<double, 3>& fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence() || n.size() != 3) Fail(key, "must be a list of 3 numbers");
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!DecodeDouble(n[i], v[i]) || !std::isfinite(v[i])) Fail(key, "must be a list of 3 finite numbers" + YamlTypeNote(n[i], IsNumberScalar));
  }
  return v;
}

std::array<double, 9> YamlReader::Matrix3(const std::string& key, const std::array<double, 9>& fallback) {
  const YAML::Node n = Child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  std::array<double, 9> m{};
  auto number = [&](const YAML::Node& x, double& out) {
    if (!DecodeDouble(x, out) || !std::isfinite(out)) Fail(key, kMatrixRule + YamlTypeNote(x, IsNumberScalar));
  };
  if (!n.IsSequence() || n.size() != 3) Fail(key, kMatrixRule);
  if (n[0].IsScalar()) {
    for (std::size_t i = 0; i < 3; ++i) number(n[i], m[4 * i]);
    return m;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (!n[i].IsSequence() || n[i].size() != 3) Fail(key, kMatrixRule);
    for (std::size_t j = 0; j < 3; ++j) number(n[i][j], m[3 * i + j]);
  }
  return m;
}

YamlReader YamlReader::Section(const std::string& key) {
  const YAML::Node n = Child(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) Fail(key, "must be a section (a map of keys)");
  return YamlReader(n, KeyPath(key), source_, node_.IsDefined() ? node_.Mark() : enclosing_);
}

std::vector<YamlReader> YamlReader::List(const std::string& key) {
  const YAML::Node n = Child(key);
  std::vector<YamlReader> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) Fail(key, "must be a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) Fail(key, "element " + std::to_string(i) + " must be a map of keys");
    out.emplace_back(n[i], KeyPath(key) + "[" + std::to_string(i) + "]", source_);
  }
  return out;
}

std::vector<YamlReader> YamlReader::Elements(const std::string& key, const std::string& rule) {
  const YAML::Node n = Child(key);
  std::vector<YamlReader> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) Fail(key, rule);
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(YamlReader(AnyNode{}, n[i], KeyPath(key) + "[" + std::to_string(i) + "]", source_));
  }
  return out;
}

std::vector<std::string> YamlReader::Keys() {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) {
    keys.push_back(kv.first.Scalar());
    used_.insert(keys.back());
  }
  return keys;
}

void YamlReader::RequireOnlyKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) FailHere("must be a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::vector<std::string> sorted = allowed;
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (const auto& a : sorted) list += (list.empty() ? "" : ", ") + a;
    // The location is the misspelt key's, not its value's.
    throw InputError(Location(key, kv.first) + ": " + ClipForMessage(KeyPath(key)) + " = " + Describe(kv.second) +
                     ": unknown key (allowed: " + list + ")");
  }
}

void YamlReader::RejectUnknownKeys(const std::map<std::string, std::string>& only_when) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (used_.count(key)) continue;
    const auto other_case = only_when.find(key);
    if (other_case != only_when.end()) {
      if (kv.second.IsNull()) continue;  // `key: null` (or an empty value): not given
      throw InputError(Location(key, kv.first) + ": " + ClipForMessage(KeyPath(key)) + ": is used only with " +
                       other_case->second);
    }
    throw InputError(Location(key, kv.first) + ": " + ClipForMessage(KeyPath(key)) + ": unknown key (check the spelling; " +
                     "docs/configuration.md lists every key)");
  }
}

std::vector<double> YamlReader::NumberList(const std::string& key, std::size_t count) {
  const YAML::Node n = Child(key);
  const std::string rule = "must be a list of " + std::to_string(count) + " numbers";
  if (!n.IsSequence() || n.size() != count) Fail(key, rule);
  std::vector<double> v(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!DecodeDouble(n[i], v[i]) || std::isnan(v[i])) Fail(key, rule);
  }
  return v;
}

bool YamlReader::IsWord(const std::string& key, const std::string& word) const {
  const YAML::Node n = Lookup(key);
  return n.IsDefined() && n.IsScalar() && n.Scalar() == word;
}

void YamlReader::FailAt(const std::string& dotted, const std::string& rule) const {
  // Walk the path through maps ("a.b") and sequences ("a[2]"); stop at the first part that is
  // missing and report the deepest node found, under the whole path.
  YAML::Node node = node_;
  YAML::Mark deepest = node_.IsDefined() ? node_.Mark() : enclosing_;
  std::size_t i = 0;
  std::string last_key;
  bool found = true;
  while (i < dotted.size() && found) {
    std::size_t end = dotted.find_first_of(".[", i);
    if (end == std::string::npos) end = dotted.size();
    if (end > i) {
      last_key = dotted.substr(i, end - i);
      const YAML::Node& self = node;
      YAML::Node next = self.IsMap() ? self[last_key] : YAML::Node(YAML::NodeType::Undefined);
      if (!next.IsDefined()) {
        found = false;
        break;
      }
      node.reset(next);
      deepest = node.Mark();
    }
    i = end;
    if (i < dotted.size() && dotted[i] == '[') {
      const std::size_t close = dotted.find(']', i);
      const std::size_t index = std::stoul(dotted.substr(i + 1, close - i - 1));
      if (!node.IsSequence() || index >= node.size()) {
        found = false;
        break;
      }
      YAML::Node next = node[index];
      node.reset(next);
      deepest = node.Mark();
      i = close + 1;
    }
    if (i < dotted.size() && dotted[i] == '.') ++i;
  }
  const std::string full = KeyPath(dotted);
  std::string where;
  for (const auto& [k, flag] : source_->overrides) {
    if (k == full || full.rfind(k + ".", 0) == 0 || full.rfind(k + "[", 0) == 0) where = "--set " + ClipForMessage(flag);
  }
  if (where.empty()) {
    where = deepest.is_null() || deepest.line < 0
                ? source_->file
                : source_->file + ":" + std::to_string(deepest.line + 1) + ":" + std::to_string(deepest.column + 1);
  }
  throw InputError(where + ": " + ClipForMessage(full) + " = " + (found ? Describe(node) : "(empty)") + ": " + rule);
}

}  // namespace magsim
