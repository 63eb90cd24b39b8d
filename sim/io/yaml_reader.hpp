#pragma once
/// Strict YAML reading for configuration sections (errors that point at the input): every key is consumed by a
/// typed getter, unknown keys are rejected, and every error names `file:line:column`, the dotted key
/// path and the rule broken, e.g.
///   configs/x.yaml:12:5: controller.roll.P = -1: must be ≥ 0
/// Values changed by `--set KEY=VALUE` are reported as coming from that flag instead of a line.
/// Files and --set values are parsed by sim/io/yaml_document.hpp (one document, the node budget, no
/// recursive alias, standard tags only). The getters add the YAML type rule: a number or a boolean
/// is a plain scalar or carries its own standard tag (!!int / !!float, !!bool); text is plain,
/// quoted or !!str. `!!str 100` and `"100"` are text and are refused where a number is asked for.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace magsim {

/// Shared by all readers of one document: the file name and which dotted keys came from --set.
struct YamlSource {
  std::string file;  ///< the file as messages name it (ClipForMessage: at most 80 bytes of the path)
  std::map<std::string, std::string> overrides;  ///< dotted key → "KEY=VALUE" as given
};

/// The whole text of a configuration file: ReadInputFile (core/input_file.hpp) with the
/// configuration cap. Throws InputError naming `path` for a directory, a file that is not regular,
/// one above the cap, one that cannot be opened (with the system's reason) or a read error.
std::string ReadConfigText(const std::string& path);

/// Throws InputError "file:L:C: key.path: duplicate key (first at line L0:C0)" for the first map in
/// `node` (depth first, in document order) that gives a key twice. yaml-cpp keeps both entries and
/// its lookup returns the first, so a repeated key would otherwise be read silently wrong. Also
/// throws "file:L:C: path: a key must be a plain text name …" for a key that is a list, a map or a
/// null, which no reader could look up.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& file);

/// Parses `text`, the configuration named `name` in messages, into a map of sections (an empty
/// document gives an empty map). Throws InputError for a YAML syntax error (with line:column), a
/// duplicate key or a document that is not a map.
YAML::Node ParseYamlConfiguration(const std::string& text, const std::string& name);

/// Applies `--set` overrides (each "dotted.key=VALUE", VALUE parsed as YAML) to `root`, a map, and
/// records them in `source`, so errors at those keys name the flag. Throws InputError for a bad flag.
void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& set_flags, YamlSource& source);

/// Loads `path` (ReadConfigText, ParseYamlConfiguration) and applies the `--set` overrides.
/// Throws InputError for an unreadable file or a directory, and as the two functions above.
YAML::Node LoadYamlWithOverrides(const std::string& path, const std::vector<std::string>& set_flags,
                                 YamlSource& source);

class YamlReader {
 public:
  /// `enclosing` is where the nearest enclosing map that exists starts: an error about a key of a
  /// section missing from the file points there rather than at no line at all.
  YamlReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source,
             YAML::Mark enclosing = YAML::Mark::null_mark());

  bool Has(const std::string& key) const;
  double Number(const std::string& key, double fallback);
  double RequiredNumber(const std::string& key);
  int Integer(const std::string& key, int fallback);
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  std::string RequiredString(const std::string& key);
  /// A required name that becomes part of a file name or a CSV cell: a non-empty word of letters,
  /// digits, _ or -. `use` ends the error message, e.g. "it names the CSV file".
  std::string RequiredWord(const std::string& key, const std::string& use);
  /// One of `choices`.
  std::string Choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
  std::array<double, 3> Vector3(const std::string& key, const std::array<double, 3>& fallback);
  /// A list of exactly `count` strings (e.g. orbit.tle: the two lines of a TLE).
  std::vector<std::string> Strings(const std::string& key, std::size_t count);
  /// A whole number in [0, 2⁶⁴ − 1] written in decimal digits (seeds).
  std::uint64_t Unsigned64(const std::string& key, std::uint64_t fallback);
  /// True when the key holds a sequence.
  bool IsList(const std::string& key) const;
  /// A sequence of strings.
  std::vector<std::string> StringList(const std::string& key, const std::vector<std::string>& fallback);
  /// The texts of a sequence of number-typed scalars (plain or !!int / !!float), for callers that
  /// parse them under their own rule; an absent key gives none. Fails with `rule` otherwise.
  std::vector<std::string> NumberTexts(const std::string& key, const std::string& rule);
  /// A 3×3 matrix given as three rows, or its diagonal as three numbers.
  std::array<double, 9> Matrix3(const std::string& key, const std::array<double, 9>& fallback);
  /// A list of `count` numbers (±.inf accepted, NaN not: the caller's range decides).
  std::vector<double> NumberList(const std::string& key, std::size_t count);
  /// True when the key holds a scalar equal to `word` (bdot.gain: avanzini_giulietti).
  bool IsWord(const std::string& key, const std::string& word) const;

  /// Sub-section (a map); an absent key gives an empty section whose getters return the fallbacks.
  YamlReader Section(const std::string& key);
  /// Elements of a sequence, each as a reader (for lists of maps).
  std::vector<YamlReader> List(const std::string& key);
  /// Elements of a sequence whatever each one is (a scalar, a list or a map), each as a reader of
  /// that element at path `key[i]`: for lists that mix plain values and maps (a Monte Carlo
  /// `choice`). An absent key gives none; anything but a sequence fails with `rule`.
  std::vector<YamlReader> Elements(const std::string& key, const std::string& rule);

  /// The keys of this map in document order (none when it is not a map); each counts as read.
  std::vector<std::string> Keys();
  /// The node this reader reads, for a caller that passes it on as YAML text (a Monte Carlo group's
  /// overrides) or reads an element of Elements() itself.
  const YAML::Node& node() const { return node_; }
  /// Where this node (given a key: that key's value) is: "file:line:column", or the --set flag that
  /// gave it.
  std::string Position(const std::string& key = "") const {
    return key.empty() ? Location("", node_) : Location(key, Lookup(key));
  }
  /// Before anything is read: fails unless this node is a map whose keys are all in `allowed`,
  /// naming the first other key and listing the allowed ones. For maps whose keys decide how the
  /// rest is read (a dispersion's one distribution), where a misspelt key must be named first.
  void RequireOnlyKeys(const std::vector<std::string>& allowed) const;

  /// Rejects every key of this map that no getter asked for. Call after reading a section.
  /// `only_when` names keys that belong to another case of the section (key → "type: keplerian"): they
  /// are reported as "is used only with type: keplerian" rather than as unknown.
  void RejectUnknownKeys(const std::map<std::string, std::string>& only_when = {}) const;

  /// Throws InputError "<location>: <path.key> = <value>: <rule>".
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;
  /// Throws InputError "<location>: <path> = <value>: <rule>" about this node itself.
  [[noreturn]] void FailHere(const std::string& rule) const;
  /// Fails at a key below this section: `dotted` may name nested keys and list elements
  /// ("model.degree", "loops[1].name"); the location is the deepest node of that path that exists.
  [[noreturn]] void FailAt(const std::string& dotted, const std::string& rule) const;
  /// Checks a numeric rule and fails with it.
  void Require(bool ok, const std::string& key, const std::string& rule) const {
    if (!ok) Fail(key, rule);
  }
  const std::string& path() const { return path_; }

 private:
  struct AnyNode {};  // Elements(): a reader of a list element, which need not be a map
  YamlReader(AnyNode, YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source);
  YAML::Node Child(const std::string& key);  // marks the key as used
  YAML::Node Lookup(const std::string& key) const;
  std::string KeyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string Location(const std::string& key, const YAML::Node& node) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlSource> source_;
  YAML::Mark enclosing_;
  std::set<std::string> used_;
};

}  // namespace magsim
