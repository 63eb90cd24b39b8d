#include "yaml_document.hpp"

#include <initializer_list>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "core/input_error.hpp"
#include "core/input_file.hpp"

namespace magsim {
namespace {

constexpr const char* kCorePrefix = "tag:yaml.org,2002:";

// What a node's tag may be. yaml-cpp reports "?" for an untagged plain scalar or collection and "!"
// for an untagged quoted (or block) scalar; an explicit tag comes resolved, `!!str` as
// "tag:yaml.org,2002:str", `!foo` as "!foo".
bool ScalarTagAllowed(const std::string& tag) {
  if (tag == "?" || tag == "!") return true;
  for (const char* type : {"str", "int", "float", "bool", "null"}) {
    if (tag == CoreTag(type)) return true;
  }
  return false;
}

// A tag as the user wrote it: "!!str" for the core ones, else as resolved.
std::string ShownTag(const std::string& tag) {
  const std::string prefix = kCorePrefix;
  if (tag.rfind(prefix, 0) == 0) return "!!" + tag.substr(prefix.size());
  return tag;
}

// Thrown out of the event handler to stop the parse at the first broken rule.
struct Refusal {
  YAML::Mark mark;
  std::string rule;
};

// Counts nodes with aliases expanded, finds recursive aliases and checks tags, one event at a time.
// Sizes saturate at kMaxYamlNodes + 1, so no count can overflow however deep the aliases nest.
class DocumentCheck final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw Refusal{mark, "a second YAML document starts here; a configuration file holds exactly one document "
                          "(remove the --- or ... line and what follows, or merge the documents)"};
    }
  }
  void OnDocumentEnd() override { first_ended_ = true; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { Leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, const std::string&) override {
    if (!ScalarTagAllowed(tag)) Refuse(mark, tag, "a scalar", "!!str, !!int, !!float, !!bool or !!null");
    Leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Open& o : open_) {
      if (o.anchor == anchor) {
        throw Refusal{mark, "recursive alias: it refers to a node that contains it (an anchor may only be "
                            "referred to after its node ends)"};
      }
    }
    const auto it = anchor_sizes_.find(anchor);
    Add(mark, it == anchor_sizes_.end() ? 1 : it->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    if (tag != "?" && tag != CoreTag("seq")) Refuse(mark, tag, "a list", "!!seq");
    Start(mark, anchor);
  }
  void OnSequenceEnd() override { End(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    if (tag != "?" && tag != CoreTag("map")) Refuse(mark, tag, "a map", "!!map");
    Start(mark, anchor);
  }
  void OnMapEnd() override { End(); }

  /// True once the first document is complete: a later syntax error belongs to a second one.
  bool first_ended() const { return first_ended_; }

 private:
  struct Open {
    YAML::anchor_t anchor;  // 0: none
    std::size_t size;       // nodes so far, this one included (saturated)
  };

  [[noreturn]] static void Refuse(const YAML::Mark& mark, const std::string& tag, const char* kind,
                                  const char* allowed) {
    throw Refusal{mark, "tag " + ClipForMessage(ShownTag(tag)) + " on " + kind + ": magsim reads untagged values or " +
                            "the standard tag " + allowed + " (other tags would be ignored or misread)"};
  }

  static std::size_t Saturated(std::size_t a, std::size_t b) {
    return a + b > kMaxYamlNodes ? kMaxYamlNodes + 1 : a + b;
  }

  // `count` more nodes at `mark`, in the open collection (if any) and in the document.
  void Add(const YAML::Mark& mark, std::size_t count) {
    total_ = Saturated(total_, count);
    if (total_ > kMaxYamlNodes) {
      throw Refusal{mark, "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                              " nodes (every alias counted as the whole node it repeats): the node budget of a "
                              "configuration"};
    }
    if (!open_.empty()) open_.back().size = Saturated(open_.back().size, count);
  }
  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    Add(mark, 1);
    if (anchor != 0) anchor_sizes_[anchor] = 1;
  }
  void Start(const YAML::Mark& mark, YAML::anchor_t anchor) {
    Add(mark, 1);
    if (open_.size() >= kMaxYamlDepth) {
      throw Refusal{mark, "lists and maps nested more than " + std::to_string(kMaxYamlDepth) +
                              " levels deep (a configuration needs a handful)"};
    }
    open_.push_back({anchor, 1});
  }
  void End() {
    const Open done = open_.back();
    open_.pop_back();
    if (done.anchor != 0) anchor_sizes_[done.anchor] = done.size;
    // The parent already counted this node's own start; it gains the children.
    if (!open_.empty()) open_.back().size = Saturated(open_.back().size, done.size - 1);
  }

  int documents_{0};
  bool first_ended_{false};
  std::size_t total_{0};
  std::vector<Open> open_;  // at most kMaxYamlDepth
  std::unordered_map<YAML::anchor_t, std::size_t> anchor_sizes_;
};

std::string Located(const std::string& where, const YAML::Mark& mark) {
  // A flag (--set …) has no lines of its own; a file does.
  if (where.rfind("--set ", 0) == 0 || mark.is_null() || mark.line < 0) return where;
  return where + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

}  // namespace

std::string CoreTag(const char* type) { return std::string(kCorePrefix) + type; }

namespace {

bool TaggedAs(const YAML::Node& n, std::initializer_list<const char*> types) {
  const std::string& tag = n.Tag();
  if (tag == "?") return true;
  for (const char* type : types) {
    if (tag == CoreTag(type)) return true;
  }
  return false;
}

}  // namespace

bool IsNumberScalar(const YAML::Node& n) { return n.IsScalar() && TaggedAs(n, {"int", "float"}); }
bool IsBoolScalar(const YAML::Node& n) { return n.IsScalar() && TaggedAs(n, {"bool"}); }
bool IsTextScalar(const YAML::Node& n) { return n.IsScalar() && (n.Tag() == "!" || TaggedAs(n, {"str"})); }

std::string YamlTagText(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  if (tag.empty() || tag == "?") return "";
  if (tag == "!") return n.IsScalar() ? "quoted" : "";
  return ClipForMessage(ShownTag(tag));
}

std::string YamlTypeNote(const YAML::Node& n, bool (*typed)(const YAML::Node&)) {
  if (!n.IsDefined() || !n.IsScalar() || typed(n)) return "";
  const std::string tag = YamlTagText(n);
  if (tag.empty()) return "";
  return tag == "quoted" ? " (a quoted value is text)" : " (the tag " + tag + " makes it another type)";
}

YAML::Node ParseYamlDocument(const std::string& text, const std::string& where) {
  DocumentCheck check;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    // A second call sees a second document, which is refused when it starts (or when it fails to
    // scan: then its syntax error is reported, which refuses it just as well).
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const Refusal& r) {
    throw InputError(Located(where, r.mark) + ": " + r.rule);
  } catch (const YAML::Exception& e) {
    const std::string rule =
        check.first_ended() ? "a second YAML document (malformed) after the first: " : "YAML syntax error: ";
    throw InputError(Located(where, e.mark) + ": " + rule + e.msg);
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {  // not expected after the check; kept an input error
    throw InputError(Located(where, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  return ParseYamlDocument(ReadInputFile(path, kMaxConfigFileBytes, "configuration"), ClipForMessage(path));
}

}  // namespace magsim
