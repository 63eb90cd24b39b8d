#pragma once
/// Shared by the libFuzzer targets of tests/fuzz (one target per parser, README "Guarantees").
/// The rule every target checks: for any bytes, a parser either succeeds or throws InputError.
/// Any other exception escapes LLVMFuzzerTestOneInput, and libFuzzer reports it as a crash, as it
/// does for ASan/UBSan reports and for a failed MAGSIM_FUZZ_CHECK.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"

namespace magsim_fuzz {

namespace fs = std::filesystem;

/// An invariant of the target; aborts (a libFuzzer finding) with the condition's text.
#define MAGSIM_FUZZ_CHECK(condition)                                                     \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      std::fprintf(stderr, "MAGSIM_FUZZ_CHECK failed: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                      \
    }                                                                                    \
  } while (0)

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A directory of this fuzzing process, kept for its lifetime (the loaders read files by path).
inline const fs::path& ScratchDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("magsim_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string WriteScratch(const std::string& name, std::string_view text) {
  const fs::path p = ScratchDir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return p.string();
}

/// The parts of `text` separated by lines holding exactly `separator` (the first part comes first;
/// a missing separator gives one part). Lets one input carry a file plus --set flags, or two files.
inline std::vector<std::string> SplitSections(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  const std::string marker = "\n" + separator + "\n";
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(marker, start);
    if (at == std::string::npos) {
      parts.push_back(text.substr(start));
      return parts;
    }
    parts.push_back(text.substr(start, at - start + 1));
    start = at + marker.size();
  }
}

/// Non-empty lines of `text` (the --set flags of a section).
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    if (nl > start) lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

/// The input format of the loader targets: a YAML file, optionally followed by a line `#--set` and
/// one KEY=VALUE flag per line. Writes the file as `name` and returns its path and the flags.
struct FileAndFlags {
  std::string path;
  std::vector<std::string> set_flags;
};
inline FileAndFlags WriteFileAndFlags(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = SplitSections(Text(data, size), "#--set");
  FileAndFlags r{WriteScratch(name, parts[0]), {}};
  for (std::size_t i = 1; i < parts.size(); ++i) {
    for (const std::string& flag : Lines(parts[i])) r.set_flags.push_back(flag);
  }
  return r;
}

}  // namespace magsim_fuzz
