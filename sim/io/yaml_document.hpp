#pragma once
/// One YAML document, checked before yaml-cpp builds its node graph. yaml-cpp 0.7 links an alias to
/// the anchored node itself, so `&a [1, *a]` becomes a cycle (any recursive walk of it overflows the
/// stack) and ten nested levels of ten aliases each become 10¹⁰ nodes to every walk. The text is
/// therefore first run through yaml-cpp's event parser (YAML::Parser), which sees each alias once,
/// and refused with `file:line:column` when:
///   - an alias refers to a node that is still open (a recursive alias);
///   - the document would hold more than kMaxYamlNodes nodes with every alias expanded (the node
///     budget; an alias counts as the whole subtree it stands for);
///   - lists and maps nest more than kMaxYamlDepth levels deep;
///   - a second document follows the first (after `---` or `...`), even a malformed one;
///   - a node carries a tag other than the standard ones of its kind: !!str, !!int, !!float,
///     !!bool, !!null on scalars, !!seq on lists, !!map on maps (custom tags such as !foo, %TAG
///     handles and !!binary are refused rather than silently ignored). Whether a standard tag fits
///     the key (`!!str 100` where a number is asked for) is the typed getters' rule
///     (sim/io/yaml_reader.hpp).
/// Only then is the document loaded; every later walk is bounded by the budget.
#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

namespace magsim {

/// Most nodes a document may expand to (scalars, lists, maps; an alias counts as its whole subtree).
/// 250 times the largest shipped configuration, and small enough that the walks over it take
/// milliseconds.
inline constexpr std::size_t kMaxYamlNodes = 20000;

/// Parses `text` under the rules above. `where` names the text in messages: a file name (messages
/// then read "file:line:col: rule") or a flag such as "--set KEY=VALUE" (then "flag: rule").
/// An empty document gives a null node. Throws InputError; never lets a YAML::Exception out.
YAML::Node ParseYamlDocument(const std::string& text, const std::string& where);

/// Deepest nesting of lists and maps: keeps every recursive walk (duplicate keys, messages) shallow.
inline constexpr std::size_t kMaxYamlDepth = 64;

/// ReadInputFile(path, kMaxConfigFileBytes, "configuration") followed by ParseYamlDocument.
YAML::Node LoadYamlFile(const std::string& path);

/// The standard tag of YAML's core schema named `type` ("str", "int", …) as yaml-cpp reports it.
std::string CoreTag(const char* type);

/// The YAML type rule of magsim's readers: a number is a plain scalar or tagged !!int / !!float, a
/// boolean plain or !!bool, text plain, quoted or !!str. (`!!str 100` and `"100"` are text in YAML
/// and are not read as the number 100.)
bool IsNumberScalar(const YAML::Node& n);
bool IsBoolScalar(const YAML::Node& n);
bool IsTextScalar(const YAML::Node& n);
/// The tag of a node as written ("!!str", "!foo"), "quoted" for an untagged quoted scalar, "" for
/// an untagged one.
std::string YamlTagText(const YAML::Node& n);
/// Why a scalar was refused, for the end of a rule, when `typed` (one of the three above) says it
/// has the wrong YAML type: " (a quoted value is text)", " (the tag !!str makes it another type)";
/// "" when the type was right (the value itself was wrong) or the node is no scalar.
std::string YamlTypeNote(const YAML::Node& n, bool (*typed)(const YAML::Node&));

}  // namespace magsim
