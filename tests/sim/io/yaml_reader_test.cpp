// The strict reader's list and key accessors for documents whose lists mix plain values and maps
// (the Monte Carlo spec). Truth: the documents are written here, so every element's type, path and
// line:column is known by construction; the messages are the reader's contract
// (sim/io/yaml_reader.hpp: "<file:line:col>: <path> = <value>: <rule>").
#include "sim/io/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/input_error.hpp"

namespace magsim {
namespace {

YamlReader Read(const std::string& text) {
  const YAML::Node root = ParseYamlConfiguration(text, "t.yaml");
  return YamlReader(root, "", std::make_shared<const YamlSource>(YamlSource{"t.yaml", {}}));
}

std::string Message(const auto& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(YamlReaderElements, MixedListsGiveOneReaderPerElementWithItsPath) {
  YamlReader r = Read("choice:\n  - 5\n  - [1, 2]\n  - {label: a, set: {x.y: 1}}\n");
  std::vector<YamlReader> items = r.Elements("choice", "must be a list");
  ASSERT_EQ(items.size(), 3u);
  EXPECT_TRUE(items[0].node().IsScalar());
  EXPECT_EQ(items[0].node().Scalar(), "5");
  EXPECT_TRUE(items[1].node().IsSequence());
  EXPECT_TRUE(items[2].node().IsMap());
  EXPECT_EQ(items[2].String("label", ""), "a");
  EXPECT_EQ(items[2].Section("set").Keys(), std::vector<std::string>{"x.y"});
  // Element paths and positions: line 3 column 5 is the second element's "[".
  EXPECT_EQ(items[1].Position(), "t.yaml:3:5");
  EXPECT_EQ(Message([&] { items[0].FailHere("no"); }), "t.yaml:2:5: choice[0] = 5: no");
  EXPECT_EQ(Message([&] { items[2].Fail("label", "no"); }), "t.yaml:4:13: choice[2].label = a: no");
  r.RejectUnknownKeys();  // `choice` was read
}

TEST(YamlReaderElements, AbsentGivesNoneAndAScalarFailsWithTheCallersRule) {
  YamlReader r = Read("a: 3\n");
  EXPECT_TRUE(r.Elements("b", "rule").empty());
  EXPECT_EQ(Message([&] { r.Elements("a", "must be a list of entries"); }), "t.yaml:1:4: a = 3: must be a list of entries");
}

TEST(YamlReaderKeys, KeysComeInDocumentOrderAndCountAsRead) {
  YamlReader r = Read("z: 1\na: 2\nm: 3\n");
  EXPECT_EQ(r.Keys(), (std::vector<std::string>{"z", "a", "m"}));
  r.RejectUnknownKeys();  // nothing left unread: no throw
}

TEST(YamlReaderRequireOnlyKeys, TheFirstOtherKeyIsNamedAtItsOwnPositionWithTheSortedAllowedList) {
  const YamlReader r = Read("min: 0\nmaxx: 3\n");
  EXPECT_EQ(Message([&] { r.RequireOnlyKeys({"size", "min", "max"}); }),
            "t.yaml:2:1: maxx = 3: unknown key (allowed: max, min, size)");
  EXPECT_EQ(Message([&] { r.RequireOnlyKeys({"maxx", "min"}); }), "(accepted)");
}

// A list, a map or a null used as a key names nothing a reader could look up; yaml-cpp returns an
// unreadable node for it, which the fuzzer met as an internal error (a Monte Carlo `set:` map with
// the key `[a]`). The document pass refuses it for every reader, at the key's own line:column.
TEST(YamlDocumentKeys, ListMapAndNullKeysAreRefusedWhereTheyStand) {
  EXPECT_EQ(Message([] { Read("a:\n  [x]: 1\n"); }),
            "t.yaml:2:3: a: key [x]: a key must be a plain text name (not a list, a map or a null)");
  EXPECT_EQ(Message([] { Read("set: {{x: 1}: 2}\n"); }),
            "t.yaml:1:7: set: key {x: 1}: a key must be a plain text name (not a list, a map or a null)");
  EXPECT_EQ(Message([] { Read("~: 1\n"); }),
            "t.yaml:1:1: key (empty): a key must be a plain text name (not a list, a map or a null)");
  EXPECT_EQ(Message([] { Read("l:\n  - {? : 1}\n"); }).rfind("t.yaml:2:", 0), 0u);
  EXPECT_EQ(Message([] { Read("a: {b: 1}\n'~': 2\n"); }), "(accepted)");  // quoted text is a name
}

}  // namespace
}  // namespace magsim
