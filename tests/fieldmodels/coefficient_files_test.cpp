// Coefficient file readers (SHC, COF) and the time dependence of the coefficients.
//
// Truth sources: the official files themselves (data/, formats and provenance in data/README.md)
// — spot values are read off the file text by eye and written here; the format rules of the README;
// linear interpolation/extrapolation as defined there. Malformed files are made at run time by
// mutating a copy of a real file's text in a temporary directory; each case asserts that the
// InputError names the file path and the line ("path:<line>:") and the rule broken.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fieldmodels/coefficient_files.hpp"
#include "fieldmodels/field_model.hpp"
#include "core/input_error.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

using magsim_test::DataFile;
using magsim_test::FindCoefficientLine;
using magsim_test::LineEnd;
using magsim_test::RebuildLine;
using magsim_test::Tokens;

// Interpolated values are a + w (b − a) of numbers ~3e4: a few ulps ≈ 1e-11 nT; 1e-9 nT is ample.
constexpr double kTol_nT = 1e-9;

using Lines = std::vector<std::string>;
Lines RealLines(const std::string& relative) {
  return magsim_test::SplitLinesKeepEnds(magsim_test::ReadText(DataFile(relative)));
}

// Writes `lines` as `name` in `dir`, reads it, and checks the InputError: it must contain
// "<path>:<line>:" and `rule`.
void ExpectErrorAt(const magsim_test::TempDir& dir, const std::string& name, const Lines& lines, int line,
                   const std::string& rule) {
  const std::string path = dir.Write(name, magsim_test::JoinLines(lines));
  try {
    ReadCoefficientFile(path);
    ADD_FAILURE() << name << ": malformed file accepted (expected line " << line << ": " << rule << ")";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string where = path + ":" + std::to_string(line) + ":";
    EXPECT_NE(msg.find(where), std::string::npos) << name << ": expected \"" << where << "\" in: " << msg;
    EXPECT_NE(msg.find(rule), std::string::npos) << name << ": expected \"" << rule << "\" in: " << msg;
  }
}

// Replaces token `index` of line `line` (1-based).
void ReplaceToken(Lines& lines, int line, std::size_t index, const std::string& value) {
  auto t = Tokens(lines[line - 1]);
  ASSERT_LT(index, t.size());
  t[index] = value;
  lines[line - 1] = RebuildLine(t, LineEnd(lines[line - 1]));
}

void Erase(Lines& lines, int line) { lines.erase(lines.begin() + (line - 1)); }
void InsertCopyAfter(Lines& lines, int line) { lines.insert(lines.begin() + line, lines[line - 1]); }
// A cut file keeps its last line's terminator, as a file truncated at a line boundary would.
Lines Head(const Lines& lines, int count) { return Lines(lines.begin(), lines.begin() + count); }

// --- The real files -----------------------------------------------------------------------------

TEST(FieldCoefficientFiles, IgrfFilesParse) {
  // Truth: the files' headers (degree 13; 1900 … last epoch) and README (IGRF12 to 2020, IGRF13 to
  // 2025, IGRF14 to 2030 = 2025 + 5 × SV). IGRF12/13 use tabs and CRLF, IGRF14 spaces and CRLF.
  struct Case {
    const char* file;
    double last_epoch;
  };
  for (const Case c : {Case{"igrf/IGRF12.SHC", 2020.0}, Case{"igrf/IGRF13.SHC", 2025.0}, Case{"igrf/IGRF14.SHC", 2030.0}}) {
    const CoefficientModel m = ReadCoefficientFile(DataFile(c.file));
    EXPECT_EQ(m.format(), CoefficientModel::Format::kShc) << c.file;
    EXPECT_EQ(m.max_degree(), 13) << c.file;
    EXPECT_EQ(m.valid_from_year(), 1900.0) << c.file;
    EXPECT_EQ(m.valid_to_year(), c.last_epoch) << c.file;
    EXPECT_EQ(m.source_path(), DataFile(c.file));
    EXPECT_EQ(m.name(), std::string(c.file).substr(5, 6));  // file stem, e.g. IGRF14
  }
}

TEST(FieldCoefficientFiles, WmmFilesParse) {
  // Truth: the files' first lines (epochs) and README (degree 12, valid epoch … epoch + 5).
  struct Case {
    const char* file;
    double epoch;
  };
  for (const Case c : {Case{"wmm/WMM2010.COF", 2010.0}, Case{"wmm/WMM2015.COF", 2015.0}, Case{"wmm/WMM2015v2.COF", 2015.0},
                       Case{"wmm/WMM2020.COF", 2020.0}, Case{"wmm/WMM2025.COF", 2025.0}}) {
    const CoefficientModel m = ReadCoefficientFile(DataFile(c.file));
    EXPECT_EQ(m.format(), CoefficientModel::Format::kCof) << c.file;
    EXPECT_EQ(m.max_degree(), 12) << c.file;
    EXPECT_EQ(m.valid_from_year(), c.epoch) << c.file;
    EXPECT_EQ(m.valid_to_year(), c.epoch + 5.0) << c.file;
  }
}

TEST(FieldCoefficientFiles, IgrfSpotValuesAndInterpolation) {
  // Truth: file values (IGRF14.SHC line 5: g10 2020.0 = −29403.41, 2025.0 = −29350.0,
  // 2030.0 = −29287.0; line 19: h33 2020 = −542.52, 2025 = −549.6; line 125: g(11,0) 1995 = 0,
  // 2000 = 2.7) and README: linear between epochs, so halfway is the mean.
  const CoefficientModel m = ReadCoefficientFile(DataFile("igrf/IGRF14.SHC"));
  EXPECT_EQ(m.At(2020.0).g(1, 0), -29403.41);
  EXPECT_EQ(m.At(2025.0).g(1, 0), -29350.0);
  EXPECT_EQ(m.At(2030.0).g(1, 0), -29287.0);
  EXPECT_NEAR(m.At(2022.5).g(1, 0), (-29403.41 + -29350.0) / 2.0, kTol_nT);
  EXPECT_NEAR(m.At(2022.5).h(3, 3), (-542.52 + -549.6) / 2.0, kTol_nT);
  EXPECT_NEAR(m.At(2021.0).g(1, 0), -29403.41 + 0.2 * (-29350.0 + 29403.41), kTol_nT);
  EXPECT_EQ(m.At(1995.0).g(11, 0), 0.0);  // degree 10 before 2000: higher degrees are zero
  EXPECT_NEAR(m.At(1997.5).g(11, 0), 1.35, kTol_nT);
  EXPECT_EQ(m.At(1900.0).g(1, 0), -31543.0);
  EXPECT_EQ(m.At(2020.0).h(1, 0), 0.0);  // h(n, 0) is zero by definition
  // Halfway between any two epochs, every coefficient is the mean of the two epochs' values.
  const GaussCoefficients a = m.At(1950.0), b = m.At(1955.0), mid = m.At(1952.5);
  for (std::size_t k = 0; k < mid.g_nT.size(); ++k) {
    EXPECT_NEAR(mid.g_nT[k], 0.5 * (a.g_nT[k] + b.g_nT[k]), kTol_nT);
    EXPECT_NEAR(mid.h_nT[k], 0.5 * (a.h_nT[k] + b.h_nT[k]), kTol_nT);
  }
  // IGRF12's 2015 g10 is the paper's Table 1 value −29442.
  EXPECT_EQ(ReadCoefficientFile(DataFile("igrf/IGRF12.SHC")).At(2015.0).g(1, 0), -29442.0);
}

TEST(FieldCoefficientFiles, CofSpotValuesAndSecularVariation) {
  // Truth: file values (WMM2020.COF line 3: n = m = 1, g = −1450.7, h = 4652.9, ġ = 7.7,
  // ḣ = −25.1 nT/yr) and README/paper Eq. 11: g(t) = g + ġ (t − epoch).
  const CoefficientModel m = ReadCoefficientFile(DataFile("wmm/WMM2020.COF"));
  EXPECT_EQ(m.At(2020.0).g(1, 1), -1450.7);
  EXPECT_EQ(m.At(2020.0).h(1, 1), 4652.9);
  EXPECT_NEAR(m.At(2021.0).g(1, 1) - m.At(2020.0).g(1, 1), 7.7, kTol_nT);
  EXPECT_NEAR(m.At(2022.5).h(1, 1), 4652.9 - 25.1 * 2.5, kTol_nT);
  EXPECT_NEAR(m.At(2025.0).g(1, 0), -29404.5 + 6.7 * 5.0, kTol_nT);
  EXPECT_EQ(m.At(2020.0).g(12, 12), -0.3);  // last row of the file (before the 9s)
}

TEST(FieldCoefficientFiles, ValidityWindow) {
  // Truth: docs/conventions.md "Time" (COF valid epoch … epoch + 5; SHC first … last column; outside
  // is an error unless the user opts in, then a warning) and README (extrapolation is linear).
  const CoefficientModel wmm = ReadCoefficientFile(DataFile("wmm/WMM2020.COF"));
  EXPECT_TRUE(wmm.IsValidAt(2025.0));
  EXPECT_FALSE(wmm.IsValidAt(2025.0001));
  EXPECT_FALSE(wmm.IsValidAt(2019.9999));
  try {
    wmm.At(2026.0);
    ADD_FAILURE() << "WMM2020 at 2026.0 accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("WMM2020"), std::string::npos) << msg;
    EXPECT_NE(msg.find(DataFile("wmm/WMM2020.COF")), std::string::npos) << msg;
    EXPECT_NE(msg.find("2026"), std::string::npos) << msg;
  }
  EXPECT_THROW(wmm.At(2019.5), InputError);
  testing::internal::CaptureStderr();
  const GaussCoefficients c = wmm.At(2026.0, ValidityPolicy::kWarnAndExtrapolate);
  const GaussCoefficients c2 = wmm.At(2027.0, ValidityPolicy::kWarnAndExtrapolate);
  const std::string warnings = testing::internal::GetCapturedStderr();
  EXPECT_NEAR(c.g(1, 1), -1450.7 + 7.7 * 6.0, kTol_nT);
  EXPECT_NEAR(c2.g(1, 1), -1450.7 + 7.7 * 7.0, kTol_nT);
  EXPECT_NE(warnings.find("warning"), std::string::npos) << warnings;
  // One warning per model, not per call.
  EXPECT_EQ(warnings.find("warning"), warnings.rfind("warning")) << warnings;

  const CoefficientModel igrf = ReadCoefficientFile(DataFile("igrf/IGRF14.SHC"));
  EXPECT_NO_THROW(igrf.At(1900.0));
  EXPECT_NO_THROW(igrf.At(2030.0));
  EXPECT_THROW(igrf.At(1899.9), InputError);
  EXPECT_THROW(igrf.At(2030.1), InputError);
  testing::internal::CaptureStderr();
  // The last segment's line: −29287.0 + (−29287.0 − −29350.0)/5 × 1 = −29274.4.
  EXPECT_NEAR(igrf.At(2031.0, ValidityPolicy::kWarnAndExtrapolate).g(1, 0), -29274.4, kTol_nT);
  testing::internal::GetCapturedStderr();

  // GeomagneticField applies the same window.
  auto shared = std::make_shared<const CoefficientModel>(ReadCoefficientFile(DataFile("wmm/WMM2020.COF")));
  GeomagneticField strict(shared, FieldKind::kReference);
  EXPECT_THROW(strict.SetDecimalYear(2026.0), InputError);
  EXPECT_NO_THROW(strict.SetDecimalYear(2024.0));
  GeomagneticField lenient(shared, FieldKind::kReference, 0, ValidityPolicy::kWarnAndExtrapolate);
  testing::internal::CaptureStderr();
  EXPECT_NO_THROW(lenient.SetDecimalYear(2026.0));
  testing::internal::GetCapturedStderr();
}

TEST(FieldCoefficientFiles, LineEndsAndSeparatorsDoNotMatter) {
  // Truth: invariant (README: CRLF and tabs or spaces are accepted): IGRF14 with LF line ends and
  // tab separators, and with h rows written with −m, gives the identical model.
  const Lines original = RealLines("igrf/IGRF14.SHC");
  Lines tabs_lf, minus_m = original;
  for (const auto& l : original) {
    const auto t = Tokens(l);
    std::string s;
    for (std::size_t i = 0; i < t.size(); ++i) s += (i ? "\t" : "") + t[i];
    tabs_lf.push_back(l[0] == '#' ? l.substr(0, l.find('\r')) + "\n" : s + "\n");
  }
  for (int n = 1; n <= 13; ++n) {
    for (int m = 1; m <= n; ++m) ReplaceToken(minus_m, FindCoefficientLine(original, n, m, 2), 1, std::to_string(-m));
  }
  magsim_test::TempDir dir;
  const CoefficientModel ref = ReadCoefficientFile(DataFile("igrf/IGRF14.SHC"));
  for (const auto& [name, lines] : {std::pair{"tabs_lf.SHC", tabs_lf}, std::pair{"minus_m.SHC", minus_m}}) {
    const CoefficientModel m = ReadCoefficientFile(dir.Write(name, magsim_test::JoinLines(lines)));
    for (double t : {1900.0, 1962.5, 2000.0, 2024.9, 2030.0}) {
      EXPECT_EQ(m.At(t).g_nT, ref.At(t).g_nT) << name << " " << t;
      EXPECT_EQ(m.At(t).h_nT, ref.At(t).h_nT) << name << " " << t;
    }
  }
}

// --- Malformed SHC files (IGRF14.SHC: comments on lines 1–2, header line 3, epochs line 4) -------

class FieldMalformedShc : public ::testing::Test {
 protected:
  void SetUp() override {
    lines_ = RealLines("igrf/IGRF14.SHC");
    ASSERT_EQ(Tokens(lines_[2]).size(), 7u);          // header on line 3
    ASSERT_EQ(Tokens(lines_[3]).size(), 27u);         // 27 epochs on line 4
    ASSERT_EQ(FindCoefficientLine(lines_, 1, 0), 5);  // first row on line 5
  }
  Lines lines_;
  magsim_test::TempDir dir_;
};

TEST_F(FieldMalformedShc, BadNumber) {
  const int line = FindCoefficientLine(lines_, 3, 2);
  Lines l = lines_;
  ReplaceToken(l, line, 6, "12x4");
  ExpectErrorAt(dir_, "bad_number.SHC", l, line, "bad number \"12x4\"");
  l = lines_;
  ReplaceToken(l, line, 7, "nan");  // parses as a double but is not finite
  ExpectErrorAt(dir_, "nan.SHC", l, line, "bad number \"nan\"");
  l = lines_;
  ReplaceToken(l, 4, 3, "19x5.0");
  ExpectErrorAt(dir_, "bad_epoch.SHC", l, 4, "bad number \"19x5.0\"");
  l = lines_;
  ReplaceToken(l, line, 1, "2.5");
  ExpectErrorAt(dir_, "fractional_m.SHC", l, line, "expected an integer for m");
}

TEST_F(FieldMalformedShc, MissingHRow) {
  // Deleting the h row of (2, 1): the next line (now the g row of (2, 2)) is where an h row was due.
  const int g_line = FindCoefficientLine(lines_, 2, 1, 1);
  const int h_line = FindCoefficientLine(lines_, 2, 1, 2);
  ASSERT_EQ(h_line, g_line + 1);
  Lines l = lines_;
  Erase(l, h_line);
  ExpectErrorAt(dir_, "missing_h.SHC", l, h_line,
                "missing h row for (n, m) = (2, 1) after the g row on line " + std::to_string(g_line));
}

TEST_F(FieldMalformedShc, MissingGRow) {
  // (a) m = 0: nothing else is out of place, so the reader finds the gap at the end of the file and
  // names its last line.
  Lines l = lines_;
  Erase(l, FindCoefficientLine(lines_, 3, 0));
  ExpectErrorAt(dir_, "missing_g30.SHC", l, static_cast<int>(l.size()), "no g row for (n, m) = (3, 0)");
  // (b) m > 0 in IGRF's own style (h rows repeat +m): the orphaned h row of (1, 1) reads as its g row,
  // and the next row (2, 0) on the same line number the deleted row had + 1 is where its h was due.
  l = lines_;
  const int g11 = FindCoefficientLine(lines_, 1, 1, 1);
  Erase(l, g11);
  ExpectErrorAt(dir_, "missing_g11.SHC", l, g11 + 1, "missing h row for (n, m) = (1, 1)");
  // (c) m > 0 with h rows written as −m: the h row itself is the offending line.
  l = lines_;
  const int g21 = FindCoefficientLine(lines_, 2, 1, 1);
  ReplaceToken(l, g21 + 1, 1, "-1");
  Erase(l, g21);
  ExpectErrorAt(dir_, "missing_g21_minus_m.SHC", l, g21, "h row for (n, m) = (2, 1) does not follow its g row");
}

TEST_F(FieldMalformedShc, TruncatedFile) {
  // Cut after the h row of (5, 5): the reader reaches the end (last line = the cut) without (6, 0).
  const int h55 = FindCoefficientLine(lines_, 5, 5, 2);
  ExpectErrorAt(dir_, "cut_after_55.SHC", Head(lines_, h55), h55, "no g row for (n, m) = (6, 0)");
  // Cut right after a g row with m > 0: its h row is missing.
  const int g42 = FindCoefficientLine(lines_, 4, 2, 1);
  ExpectErrorAt(dir_, "cut_after_g42.SHC", Head(lines_, g42), g42, "truncated file: missing h row for (n, m) = (4, 2)");
  // Cut after the header: no epochs.
  ExpectErrorAt(dir_, "cut_after_header.SHC", Head(lines_, 3), 3, "no line of epochs");
  // Only comments: no header (line 2 is the last line read).
  ExpectErrorAt(dir_, "only_comments.SHC", Head(lines_, 2), 2, "no header line");
}

TEST_F(FieldMalformedShc, DuplicateRow) {
  const int g30 = FindCoefficientLine(lines_, 3, 0);
  Lines l = lines_;
  InsertCopyAfter(l, g30);
  ExpectErrorAt(dir_, "dup_g30.SHC", l, g30 + 1, "duplicate g row for (n, m) = (3, 0)");
  // A whole g/h pair repeated after itself: the repeated g row is the duplicate.
  const int h21 = FindCoefficientLine(lines_, 2, 1, 2);
  l = lines_;
  l.insert(l.begin() + h21, {lines_[h21 - 2], lines_[h21 - 1]});
  ExpectErrorAt(dir_, "dup_pair21.SHC", l, h21 + 1, "duplicate g row for (n, m) = (2, 1)");
}

TEST_F(FieldMalformedShc, DegreeOrOrderOutOfRange) {
  const int g130 = FindCoefficientLine(lines_, 13, 0);
  Lines l = lines_;
  ReplaceToken(l, g130, 0, "14");
  ExpectErrorAt(dir_, "n14.SHC", l, g130, "degree n = 14 outside the file's range 1..13");
  const int g22 = FindCoefficientLine(lines_, 2, 2, 1);
  l = lines_;
  ReplaceToken(l, g22, 1, "3");
  ExpectErrorAt(dir_, "m_gt_n.SHC", l, g22, "order m = 3 outside 0..n for n = 2");
  l = lines_;
  ReplaceToken(l, g22, 0, "0");
  ExpectErrorAt(dir_, "n0.SHC", l, g22, "degree n = 0 outside");
}

TEST_F(FieldMalformedShc, WrongColumnCount) {
  const int g41 = FindCoefficientLine(lines_, 4, 1, 1);
  Lines l = lines_;
  auto t = Tokens(l[g41 - 1]);
  t.pop_back();
  l[g41 - 1] = RebuildLine(t, "\r\n");
  ExpectErrorAt(dir_, "short_row.SHC", l, g41, "expected 29 columns");
  t.push_back("1.0");
  t.push_back("2.0");
  l[g41 - 1] = RebuildLine(t, "\r\n");
  ExpectErrorAt(dir_, "long_row.SHC", l, g41, "expected 29 columns");
}

TEST_F(FieldMalformedShc, BadHeader) {
  Lines l = lines_;
  auto t = Tokens(l[2]);
  t.pop_back();
  l[2] = RebuildLine(t, "\r\n");
  ExpectErrorAt(dir_, "header6.SHC", l, 3, "header must have 7 fields");
  l = lines_;
  ReplaceToken(l, 3, 0, "0");
  ExpectErrorAt(dir_, "nmin0.SHC", l, 3, "nmin must be 1");
  l = lines_;
  ReplaceToken(l, 3, 1, "13.5");
  ExpectErrorAt(dir_, "nmax_frac.SHC", l, 3, "expected an integer for nmax");
  l = lines_;
  ReplaceToken(l, 3, 1, "17");
  ExpectErrorAt(dir_, "nmax17.SHC", l, 3, "nmax = 17 outside");
  l = lines_;
  ReplaceToken(l, 3, 2, "26");  // ntimes disagrees with the 27 epochs of line 4
  ExpectErrorAt(dir_, "ntimes.SHC", l, 4, "expected 26 epochs");
  l = lines_;
  ReplaceToken(l, 4, 5, "1920.0");  // 1900 1905 1910 1915 1920 1920: not increasing
  ExpectErrorAt(dir_, "epochs.SHC", l, 4, "epochs must increase strictly");
}

// --- Malformed COF files (WMM2020.COF: header line 1, rows 2–91, 9s on lines 92–93) ------------

class FieldMalformedCof : public ::testing::Test {
 protected:
  void SetUp() override {
    lines_ = RealLines("wmm/WMM2020.COF");
    ASSERT_EQ(lines_.size(), 93u);
    ASSERT_EQ(Tokens(lines_[90])[0], "12");  // line 91: (12, 12)
    ASSERT_EQ(lines_[91].substr(0, 4), "9999");
    ASSERT_EQ(FindCoefficientLine(lines_, 3, 3), 10);
  }
  Lines lines_;
  magsim_test::TempDir dir_;
};

TEST_F(FieldMalformedCof, MissingEndLineOf9s) {
  ExpectErrorAt(dir_, "no9s.COF", Head(lines_, 91), 91, "no end line of 9s");
  ExpectErrorAt(dir_, "cut40.COF", Head(lines_, 40), 40, "no end line of 9s");
}

TEST_F(FieldMalformedCof, DuplicateRow) {
  Lines l = lines_;
  InsertCopyAfter(l, 10);
  ExpectErrorAt(dir_, "dup33.COF", l, 11, "duplicate row for (n, m) = (3, 3), first on line 10");
}

TEST_F(FieldMalformedCof, MissingRow) {
  // Without (3, 3) the reader notices at the end line (now line 91).
  Lines l = lines_;
  Erase(l, 10);
  ExpectErrorAt(dir_, "missing33.COF", l, 91, "missing row for (n, m) = (3, 3)");
}

TEST_F(FieldMalformedCof, BadNumberColumnsHeaderAndOrder) {
  Lines l = lines_;
  ReplaceToken(l, 5, 2, "2982,0");
  ExpectErrorAt(dir_, "bad_number.COF", l, 5, "bad number \"2982,0\" for g");
  l = lines_;
  auto t = Tokens(l[6]);
  t.pop_back();
  l[6] = RebuildLine(t, "\n");
  ExpectErrorAt(dir_, "columns.COF", l, 7, "expected 6 columns");
  l = lines_;
  l[0] = "    2020.0\n";
  ExpectErrorAt(dir_, "header1.COF", l, 1, "header must be");
  l = lines_;
  ReplaceToken(l, 1, 0, "20x0.0");
  ExpectErrorAt(dir_, "header_epoch.COF", l, 1, "bad number \"20x0.0\" for the epoch");
  l = lines_;
  ReplaceToken(l, 3, 1, "2");
  ExpectErrorAt(dir_, "m_gt_n.COF", l, 3, "order m = 2 outside 0..n for n = 1");
  l = lines_;
  ReplaceToken(l, 2, 3, "5.0");  // (1, 0) with h ≠ 0
  ExpectErrorAt(dir_, "h_m0.COF", l, 2, "h and hdot must be 0 for m = 0");
}

TEST(FieldCoefficientFiles, UnreadableOrUnknownFiles) {
  // Truth: definition (ReadCoefficientFile names the path and the problem).
  magsim_test::TempDir dir;
  try {
    ReadCoefficientFile(dir.File("absent.SHC"));
    ADD_FAILURE() << "missing file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.File("absent.SHC")), std::string::npos) << e.what();
  }
  const std::string txt = dir.Write("model.txt", magsim_test::ReadText(DataFile("wmm/WMM2020.COF")));
  try {
    ReadCoefficientFile(txt);
    ADD_FAILURE() << "unknown extension accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown coefficient file type"), std::string::npos) << e.what();
  }
  // Extensions compare case-insensitively.
  const std::string lower = dir.Write("wmm2020.cof", magsim_test::ReadText(DataFile("wmm/WMM2020.COF")));
  EXPECT_EQ(ReadCoefficientFile(lower).max_degree(), 12);
}

}  // namespace
}  // namespace magsim
