#include "coefficient_files.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "core/constants.hpp"
#include "field_model.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"

namespace magsim {
namespace {

// Reads lines, strips CR, remembers the line number for messages.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& path) : in_(in), path_(ClipForMessage(path)) {}

  // Next line that is neither blank nor (if skip_comments) a `#` comment; nullopt at end of file.
  std::optional<std::vector<std::string_view>> NextRow(bool skip_comments) {
    while (std::getline(in_, line_)) {
      ++line_number_;
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      const auto first = line_.find_first_not_of(" \t");
      if (first == std::string::npos) continue;
      if (skip_comments && line_[first] == '#') continue;
      return Split(line_);
    }
    if (in_.bad()) Fail("read error");
    return std::nullopt;
  }

  [[noreturn]] void Fail(const std::string& rule) const {
    throw InputError(path_ + ":" + std::to_string(line_number_) + ": " + rule);
  }

  double Number(std::string_view token, const char* what) const {
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value)) {
      Fail("bad number " + QuoteForMessage(token) + " for " + what);
    }
    return value;
  }

  int Integer(std::string_view token, const char* what) const {
    const double v = Number(token, what);
    if (v != std::floor(v) || std::fabs(v) > 1e6) {
      Fail(std::string("expected an integer for ") + what + ", got " + QuoteForMessage(token));
    }
    return static_cast<int>(v);
  }

  int line_number() const { return line_number_; }

 private:
  static std::vector<std::string_view> Split(const std::string& s) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
      if (i > start) tokens.emplace_back(s.data() + start, i - start);
    }
    return tokens;
  }

  std::istream& in_;
  std::string path_;
  std::string line_;
  int line_number_{0};
};

std::string Str(int v) { return std::to_string(v); }

// Bounds that no real model comes near and that keep every field inside the evaluation range
// (field_model.hpp) finite: |g|, |h| peak at 31 543 nT (IGRF g10 in 1900), secular variation at
// ~150 nT/yr, and IGRF-14 has 27 epochs.
constexpr double kMaxCoefficient_nT = 1e6;
constexpr double kMaxSecularVariation_nT_yr = 1e5;
constexpr int kMaxEpochs = 1000;

struct Limit {
  double value;
  const char* text;  // for the message
};
constexpr Limit kCoefficientLimit{kMaxCoefficient_nT, "1e6 nT"};
constexpr Limit kSecularVariationLimit{kMaxSecularVariation_nT_yr, "1e5 nT/yr"};

double Coefficient(const LineReader& r, std::string_view token, const char* what, Limit limit) {
  const double v = r.Number(token, what);
  if (std::fabs(v) > limit.value) {
    r.Fail(std::string(what) + " = " + ClipForMessage(token) + ": |value| must be ≤ " + limit.text);
  }
  return v;
}

double Epoch(const LineReader& r, std::string_view token, const char* what) {
  const double v = r.Number(token, what);
  if (v < kMinFieldYear || v > kMaxFieldYear) {
    r.Fail(std::string(what) + " = " + ClipForMessage(token) + ": must be a decimal year within [1000, 3000]");
  }
  return v;
}

// Checks a row's (n, m) against the degree range; shared by both formats.
void CheckDegreeOrder(const LineReader& r, int n, int m, int nmin, int nmax) {
  if (n < nmin || n > nmax) {
    r.Fail("degree n = " + Str(n) + " outside the file's range " + Str(nmin) + ".." + Str(nmax));
  }
  if (m < 0 || m > n) r.Fail("order m = " + Str(m) + " outside 0..n for n = " + Str(n));
}

}  // namespace

CoefficientModel ReadShc(std::istream& in, const std::string& path, const std::string& model_name) {
  LineReader r(in, path);
  auto header = r.NextRow(true);
  if (!header) r.Fail("truncated file: no header line `nmin nmax ntimes spline_order nsteps tstart tend`");
  if (header->size() != 7) {
    r.Fail("header must have 7 fields (nmin nmax ntimes spline_order nsteps tstart tend), found " +
           Str(static_cast<int>(header->size())));
  }
  const int nmin = r.Integer((*header)[0], "nmin");
  const int nmax = r.Integer((*header)[1], "nmax");
  const int ntimes = r.Integer((*header)[2], "ntimes");
  if (nmin != 1) r.Fail("nmin must be 1 for a main-field model, found " + Str(nmin));
  if (nmax < 1 || nmax > kMaxDegree) r.Fail("nmax = " + Str(nmax) + " outside 1.." + Str(kMaxDegree));
  if (ntimes < 1 || ntimes > kMaxEpochs) {
    r.Fail("ntimes must be within [1, " + Str(kMaxEpochs) + "], found " + Str(ntimes));  // before any allocation
  }

  auto epoch_row = r.NextRow(true);
  if (!epoch_row) r.Fail("truncated file: no line of epochs");
  if (static_cast<int>(epoch_row->size()) != ntimes) {
    r.Fail("expected " + Str(ntimes) + " epochs (ntimes), found " + Str(static_cast<int>(epoch_row->size())));
  }
  std::vector<double> epochs;
  for (auto token : *epoch_row) {
    epochs.push_back(Epoch(r, token, "an epoch"));
    if (epochs.size() > 1 && epochs.back() <= epochs[epochs.size() - 2]) r.Fail("epochs must increase strictly");
  }

  std::vector<GaussCoefficients> sets(ntimes, GaussCoefficients(nmax));
  std::vector<char> seen_g(TriangularIndex(nmax + 1, 0), 0), seen_h(seen_g.size(), 0);
  // (n, m) of a g row with m > 0 whose h row must come next (n = 0: none pending).
  struct PendingH {
    int n{0}, m{0}, line{0};
    explicit operator bool() const { return n != 0; }
    bool Is(int nn, int mm) const { return n == nn && m == mm; }
  } pending_h;
  const int expected_rows = (nmax + 1) * (nmax + 1) - 1;  // Σ_{n=1}^{N} (2n + 1)
  int rows = 0;
  while (auto row = r.NextRow(true)) {
    if (static_cast<int>(row->size()) != 2 + ntimes) {
      r.Fail("expected " + Str(2 + ntimes) + " columns (n m and " + Str(ntimes) + " values), found " +
             Str(static_cast<int>(row->size())));
    }
    const int n = r.Integer((*row)[0], "n");
    const int m_signed = r.Integer((*row)[1], "m");
    const int m = std::abs(m_signed);
    CheckDegreeOrder(r, n, m, nmin, nmax);
    bool is_h = m_signed < 0;
    if (!is_h && pending_h.Is(n, m)) is_h = true;
    if (is_h && !pending_h.Is(n, m)) {
      r.Fail("h row for (n, m) = (" + Str(n) + ", " + Str(m) + ") does not follow its g row");
    }
    if (!is_h && pending_h) {
      r.Fail("missing h row for (n, m) = (" + Str(pending_h.n) + ", " + Str(pending_h.m) +
             ") after the g row on line " + Str(pending_h.line));
    }
    const int k = TriangularIndex(n, m);
    auto& seen = is_h ? seen_h : seen_g;
    if (seen[k]) {
      r.Fail(std::string("duplicate ") + (is_h ? "h" : "g") + " row for (n, m) = (" + Str(n) + ", " + Str(m) + ")");
    }
    seen[k] = 1;
    for (int j = 0; j < ntimes; ++j) {
      const double v = Coefficient(r, (*row)[2 + j], "a coefficient", kCoefficientLimit);
      (is_h ? sets[j].h_nT : sets[j].g_nT)[k] = v;
    }
    pending_h = !is_h && m > 0 ? PendingH{n, m, r.line_number()} : PendingH{};
    ++rows;
  }
  if (pending_h) {
    r.Fail("truncated file: missing h row for (n, m) = (" + Str(pending_h.n) + ", " + Str(pending_h.m) + ")");
  }
  if (rows != expected_rows) {
    for (int n = 1; n <= nmax; ++n) {
      for (int m = 0; m <= n; ++m) {
        if (!seen_g[TriangularIndex(n, m)]) {
          r.Fail("truncated file or missing row: no g row for (n, m) = (" + Str(n) + ", " + Str(m) + "); expected " +
                 Str(expected_rows) + " coefficient rows, found " + Str(rows));
        }
      }
    }
  }
  return CoefficientModel::FromEpochs(model_name, path, std::move(epochs), std::move(sets));
}

CoefficientModel ReadCof(std::istream& in, const std::string& path, const std::string& model_name) {
  LineReader r(in, path);
  auto header = r.NextRow(false);
  if (!header) r.Fail("truncated file: no header line `epoch model-name release-date`");
  if (header->size() < 2 || header->size() > 3) {
    r.Fail("header must be `epoch model-name release-date`, found " + Str(static_cast<int>(header->size())) +
           " fields");
  }
  const double epoch = Epoch(r, (*header)[0], "the epoch");

  struct Row {
    int n, m;
    double g, h, gdot, hdot;
  };
  std::vector<Row> rows;
  std::vector<int> row_lines;
  bool ended = false;
  while (auto row = r.NextRow(false)) {
    if ((*row)[0].starts_with("9999")) {
      ended = true;
      break;
    }
    if (row->size() != 6) {
      r.Fail("expected 6 columns (n m g h gdot hdot), found " + Str(static_cast<int>(row->size())));
    }
    Row x{r.Integer((*row)[0], "n"),
          r.Integer((*row)[1], "m"),
          Coefficient(r, (*row)[2], "g", kCoefficientLimit),
          Coefficient(r, (*row)[3], "h", kCoefficientLimit),
          Coefficient(r, (*row)[4], "gdot", kSecularVariationLimit),
          Coefficient(r, (*row)[5], "hdot", kSecularVariationLimit)};
    CheckDegreeOrder(r, x.n, x.m, 1, kMaxDegree);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      if (rows[j].n == x.n && rows[j].m == x.m) {
        r.Fail("duplicate row for (n, m) = (" + Str(x.n) + ", " + Str(x.m) + "), first on line " + Str(row_lines[j]));
      }
    }
    if (x.m == 0 && (x.h != 0.0 || x.hdot != 0.0)) r.Fail("h and hdot must be 0 for m = 0");
    rows.push_back(x);
    row_lines.push_back(r.line_number());
  }
  if (!ended) r.Fail("truncated file: no end line of 9s");
  if (rows.empty()) r.Fail("no coefficient rows");
  int nmax = 0;
  for (const auto& x : rows) nmax = std::max(nmax, x.n);
  GaussCoefficients main_field(nmax), sv(nmax);
  std::vector<char> seen(TriangularIndex(nmax + 1, 0), 0);
  for (const auto& x : rows) {
    const int k = TriangularIndex(x.n, x.m);
    seen[k] = 1;
    main_field.g_nT[k] = x.g;
    main_field.h_nT[k] = x.h;
    sv.g_nT[k] = x.gdot;
    sv.h_nT[k] = x.hdot;
  }
  for (int n = 1; n <= nmax; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (!seen[TriangularIndex(n, m)]) {
        r.Fail("missing row for (n, m) = (" + Str(n) + ", " + Str(m) + ") (the file's degree is " + Str(nmax) + ")");
      }
    }
  }
  return CoefficientModel::FromSecularVariation(model_name, path, epoch, std::move(main_field), std::move(sv));
}

CoefficientModel ReadCoefficientFile(const std::string& path) {
  std::istringstream in(ReadInputFile(path, kMaxInputFileBytes, "coefficient file"));
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::toupper(c); });
  const std::string name = p.stem().string();
  if (ext == ".SHC") return ReadShc(in, path, name);
  if (ext == ".COF") return ReadCof(in, path, name);
  throw InputError(ClipForMessage(path) + ": unknown coefficient file type " + QuoteForMessage(ext) +
                   " (expected .SHC or .COF)");
}

}  // namespace magsim
