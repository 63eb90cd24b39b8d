// libFuzzer target: the checked YAML document reader (sim/io/yaml_document.hpp) on its alias, size,
// depth, tag and document-count paths, then the walks every configuration reader makes.
// Input: YAML text; a first line `#repeat N` (N ≤ 4096) repeats the rest N times up to 64 KiB, so
// that short inputs reach the node budget (20 000 nodes need about 40 kB), and `#repeat oversize`
// pads the rest to one byte over the 256 KiB file cap. (Kept below 64 KiB otherwise: a parse of
// 256 KiB takes a second under the sanitizers, and the fuzzer would spend its time there.) The
// text is read from a file (LoadYamlFile: the regular-file reader and its cap) and, when it is
// small, also as a --set value.
// Checked: only InputError is thrown; an accepted document has at most kMaxYamlNodes nodes with
// every alias expanded and at most kMaxYamlDepth levels (counted here independently, by walking the
// loaded graph, which would never end on a cycle: the count stops past the budget), and the
// duplicate-key walk and YAML::Dump finish on it.
#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/input_file.hpp"
#include "sim/io/yaml_document.hpp"
#include "sim/io/yaml_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

// Nodes of `n` with aliases expanded (a shared node counts at every place it appears), stopping
// once `budget` is passed; `depth` is the deepest nesting seen.
std::size_t CountExpanded(const YAML::Node& n, std::size_t budget, std::size_t level, std::size_t& depth) {
  if (level > depth) depth = level;
  std::size_t count = 1;
  if (n.IsSequence()) {
    for (const YAML::Node& child : n) {
      count += CountExpanded(child, budget - count, level + 1, depth);
      if (count > budget) return count;
    }
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      count += CountExpanded(kv.first, budget - count, level + 1, depth);
      if (count > budget) return count;
      count += CountExpanded(kv.second, budget - count, level + 1, depth);
      if (count > budget) return count;
    }
  }
  return count;
}

std::string Expand(const std::string& input) {
  const std::string marker = "#repeat ";
  if (input.rfind(marker, 0) != 0) return input;
  const std::size_t nl = input.find('\n');
  if (nl == std::string::npos) return input;
  std::string text = input;
  if (input.compare(marker.size(), nl - marker.size(), "oversize") == 0) {
    text.resize(std::max(text.size(), magsim::kMaxConfigFileBytes + 1), '#');
    return text;
  }
  const long n = std::strtol(input.c_str() + marker.size(), nullptr, 10);
  if (n < 1 || n > 4096) return input;
  const std::string body = input.substr(nl + 1);
  if (body.empty()) return input;
  text = input.substr(0, nl + 1);
  for (long i = 0; i < n && text.size() + body.size() <= (std::size_t{64} << 10); ++i) text += body;
  return text;
}

void Check(const YAML::Node& root, const std::string& where) {
  std::size_t depth = 0;
  // Keys are nodes too, and a map's or list's own node: the reader counts them the same way.
  MAGSIM_FUZZ_CHECK(CountExpanded(root, magsim::kMaxYamlNodes + 1, 1, depth) <= magsim::kMaxYamlNodes);
  MAGSIM_FUZZ_CHECK(depth <= magsim::kMaxYamlDepth + 1);  // + 1: the scalars inside the deepest collection
  magsim::RejectDuplicateKeys(root, where);
  (void)YAML::Dump(root);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = Expand(magsim_fuzz::Text(data, size));
  const std::string path = magsim_fuzz::WriteScratch("document.yaml", text);
  try {
    Check(magsim::LoadYamlFile(path), "document.yaml");
  } catch (const magsim::InputError&) {
  }
  if (text.size() <= 4096) {
    try {
      Check(magsim::ParseYamlDocument(text, "--set x=" + text.substr(0, 20)), "--set");
    } catch (const magsim::InputError&) {
    }
  }
  return 0;
}
