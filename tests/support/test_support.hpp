#pragma once
/// Helpers shared by the field-core and CLI tests: where the shipped coefficient files are, unique
/// temporary directories, whole-file text with its line ends kept, line-level mutation of a real
/// file's text (malformed-file tests), and running the `magsim` binary.
///
/// Included as "tests/support/test_support.hpp" (the repository root is on the include path of
/// magsim_fieldmodels). Needs MAGSIM_SOURCE_DIR and MAGSIM_BINARY_DIR from magsim_add_test.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef MAGSIM_SOURCE_DIR
#error "MAGSIM_SOURCE_DIR must be defined (magsim_add_test does it)"
#endif
#ifndef MAGSIM_BINARY_DIR
#error "MAGSIM_BINARY_DIR must be defined (magsim_add_test does it)"
#endif

namespace magsim_test {

namespace fs = std::filesystem;

/// The coefficient files the repository ships (data/README.md; checked by the data_checksums test).
inline std::string DataDir() { return (fs::path(MAGSIM_SOURCE_DIR) / "data").string(); }
/// The official test values the repository ships (tests/data/README.md).
inline std::string TestDataFile(const std::string& name) { return (fs::path(MAGSIM_SOURCE_DIR) / "tests" / "data" / name).string(); }
inline std::string DataFile(const std::string& relative) { return (fs::path(DataDir()) / relative).string(); }
inline std::string MagsimBinary() { return (fs::path(MAGSIM_BINARY_DIR) / "sim" / "magsim").string(); }

/// Whole file as bytes (CRLF and tabs preserved).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("test support: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("test support: cannot write " + path);
}

/// A fresh directory under temp_directory_path(), removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = fs::temp_directory_path() /
            ("magsim_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + std::to_string(stamp));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to `name` inside the directory and returns the full path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    WriteText(p.string(), text);
    return p.string();
  }
  /// Names of the entries in the directory (not recursive).
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

/// Lines with their terminators ("\r\n", "\n" or none for a last unterminated line), so that
/// JoinLines(SplitLinesKeepEnds(t)) == t and line k (1-based) is element k − 1.
inline std::vector<std::string> SplitLinesKeepEnds(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto nl = text.find('\n', start);
    const std::size_t end = nl == std::string::npos ? text.size() : nl + 1;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  return lines;
}

inline std::string JoinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l;
  return s;
}

/// Whitespace-separated tokens (spaces, tabs, CR, LF).
inline std::vector<std::string> Tokens(const std::string& line) {
  std::vector<std::string> t;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\n')) ++i;
    const std::size_t start = i;
    while (i < line.size() && !(line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == '\n')) ++i;
    if (i > start) t.push_back(line.substr(start, i - start));
  }
  return t;
}

/// The line end used by `line` ("\r\n", "\n" or "").
inline std::string LineEnd(const std::string& line) {
  if (line.size() >= 2 && line.compare(line.size() - 2, 2, "\r\n") == 0) return "\r\n";
  if (!line.empty() && line.back() == '\n') return "\n";
  return "";
}

/// 1-based number of the `occurrence`-th line whose first two tokens are n and m (a coefficient row);
/// throws if absent, so a test never silently mutates the wrong line.
inline int FindCoefficientLine(const std::vector<std::string>& lines, int n, int m, int occurrence = 1) {
  int seen = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto t = Tokens(lines[i]);
    if (t.size() >= 3 && t[0] == std::to_string(n) && t[1] == std::to_string(m) && ++seen == occurrence) {
      return static_cast<int>(i) + 1;
    }
  }
  throw std::runtime_error("test support: no coefficient row (" + std::to_string(n) + ", " + std::to_string(m) + ")");
}

/// Rebuilds a line from tokens with single spaces and the original line end.
inline std::string RebuildLine(const std::vector<std::string>& tokens, const std::string& end) {
  std::string s;
  for (std::size_t i = 0; i < tokens.size(); ++i) s += (i ? " " : "") + tokens[i];
  return s + end;
}

/// A shell word: single-quoted, with embedded quotes escaped.
inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CommandResult {
  int exit_code{-1};  ///< the process's exit status, −1 if it did not exit normally
  std::string out;    ///< its stdout
  std::string err;    ///< its stderr
};

/// Runs `magsim <args>` through the shell (args are inserted verbatim: quote paths with ShellQuote),
/// stdin from `stdin_path` (or /dev/null), stdout/stderr captured through files in `dir`.
/// `launcher` goes before the binary, e.g. "timeout --preserve-status -s INT 1".
inline CommandResult RunMagsim(const std::string& args, const TempDir& dir, const std::string& stdin_path = "",
                               const std::string& launcher = "") {
  static std::atomic<int> counter{0};
  const int k = counter++;
  const std::string out = dir.File("cmd" + std::to_string(k) + ".stdout");
  const std::string err = dir.File("cmd" + std::to_string(k) + ".stderr");
  const std::string cmd = (launcher.empty() ? "" : launcher + " ") + ShellQuote(MagsimBinary()) + " " + args + " <" +
                          ShellQuote(stdin_path.empty() ? std::string("/dev/null") : stdin_path) + " >" + ShellQuote(out) +
                          " 2>" + ShellQuote(err);
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = ReadText(out);
  r.err = ReadText(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return r;
}

/// Splits a CSV line on commas (no quoting is used by magsim).
inline std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

/// Non-empty lines of `text` without their line ends.
inline std::vector<std::string> NonEmptyLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

/// The rows of a CSV file as column name → cell; throws when a row's length differs from the header's.
inline std::vector<std::map<std::string, std::string>> CsvRows(const std::string& path) {
  const std::vector<std::string> lines = NonEmptyLines(ReadText(path));
  if (lines.empty()) throw std::runtime_error(path + ": no header");
  const std::vector<std::string> header = SplitCsv(lines.front());
  std::vector<std::map<std::string, std::string>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = SplitCsv(lines[i]);
    if (cells.size() != header.size()) throw std::runtime_error(path + ": line " + std::to_string(i + 1) + " has the wrong cell count");
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace magsim_test
