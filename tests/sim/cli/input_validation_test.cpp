// Every hostile input the audit found, and its siblings, gives a
// located message and exit status 2 (or an exact result), never a crash, a nan or a silent misreading.
// Truth sources: the input contract of the README and the project's error-message rule (`file:line[:col]: key = value:
// rule`, exit status 2, nothing written), the documented ranges (field_model.hpp, campaign_spec.hpp,
// scenario_config.cpp), exact integer arithmetic for step counts (2147483648.5 s / 0.5 s =
// 4294967297 steps), and the audit's reproductions quoted in the issue.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/merge.hpp"
#include "sim/montecarlo/run_row.hpp"
#include "sim/config/scenario_config.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::CommandResult;
using magsim_test::RunMagsim;
using magsim_test::ShellQuote;
using magsim_test::TempDir;

const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
constexpr const char* kGeodeticHeader = "decimal_year,latitude_deg,longitude_deg,altitude_km";
constexpr const char* kGeocentricHeader = "decimal_year,latitude_deg,longitude_deg,radius_km";

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The message of the InputError `f` throws, or "(accepted)".
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// `magsim <args>` must refuse its input: status 2, `part` in the message, nothing on stdout.
void ExpectRefused(const CommandResult& r, const std::string& part, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\nstderr: " << r.err;
  EXPECT_TRUE(Contains(r.err, part)) << what << "\nexpected: " << part << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << what << "\nstdout: " << r.out;
  EXPECT_FALSE(Contains(r.err, "internal error")) << what << "\nstderr: " << r.err;
}

// A small campaign (3 runs of a 200 s maneuver, one two-label grid) run by the library into `dir/name`.
std::string RunSmallCampaign(const TempDir& dir, const std::string& name, std::string* spec_path = nullptr) {
  const std::string spec = dir.Write("mc.yaml", "base: " + kPaperConfig +
                                                    "\nruns: 3\nseed: 7\nset: [duration_s=200]\n"
                                                    "dispersions:\n"
                                                    "  - {key: allocation.method, grid: [eq24, least_squares]}\n"
                                                    "  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}\n");
  if (spec_path) *spec_path = spec;
  mc::CampaignOptions o;
  o.output_dir = dir.File(name);
  o.threads = 1;
  o.progress = false;
  mc::RunCampaign(mc::LoadCampaignSpec(spec), o);
  return o.output_dir;
}

// Replaces line `number` (1-based) of `path` by `transform(line)`.
template <typename F>
void EditLine(const std::string& path, int number, F&& transform) {
  auto lines = magsim_test::SplitLinesKeepEnds(magsim_test::ReadText(path));
  std::string& line = lines.at(static_cast<std::size_t>(number - 1));
  const std::string end = magsim_test::LineEnd(line);
  line = transform(line.substr(0, line.size() - end.size())) + end;
  magsim_test::WriteText(path, magsim_test::JoinLines(lines));
}

std::size_t Columns(const std::string& line) { return mc::SplitCsvLine(line).size(); }

// ---------------------------------------------------------------------------------------------
// Class 1: tables with wrong column counts (audit: `sed -i '3s/,.*//' D/runs.csv; magsim mc merge`
// segfaulted, exit 139).

TEST(McTables, MergeOfARowWithTooFewOrTooManyFieldsNamesFileLineAndCounts) {
  const TempDir dir;
  const std::string d = RunSmallCampaign(dir, "d");
  const std::string csv = d + "/runs.csv";
  const std::string header = magsim_test::NonEmptyLines(magsim_test::ReadText(csv)).front();
  const std::size_t n = Columns(header);
  const std::string pristine = magsim_test::ReadText(csv);
  struct Case {
    std::string what;
    std::string (*edit)(const std::string&);
    std::string found;
  };
  const std::vector<Case> cases = {
      {"first field only (the audit's sed)", [](const std::string& l) { return l.substr(0, l.find(',')); }, "1"},
      {"one field short", [](const std::string& l) { return l.substr(0, l.rfind(',')); }, std::to_string(n - 1)},
      {"one field extra", [](const std::string& l) { return l + ",x"; }, std::to_string(n + 1)},
  };
  for (const Case& c : cases) {
    magsim_test::WriteText(csv, pristine);
    EditLine(csv, 3, c.edit);
    const std::string expected = csv + ":3: expected " + std::to_string(n) + " columns, found " + c.found;
    EXPECT_EQ(ErrorOf([&] { mc::MergeCampaigns({d}, dir.File("m_lib")); }), expected) << c.what;
    const CommandResult r = RunMagsim("mc merge --output " + ShellQuote(dir.File("m")) + " " + ShellQuote(d), dir);
    ExpectRefused(r, expected, c.what);
    EXPECT_FALSE(fs::exists(dir.File("m"))) << c.what;
  }
  // A header that lacks a column the summaries address (the grid's) is refused at line 1.
  magsim_test::WriteText(csv, pristine);
  EditLine(csv, 1, [](const std::string& l) {
    std::string h = l;
    h.replace(h.find("allocation.method"), std::string("allocation.method").size(), "renamed");
    return h;
  });
  EXPECT_EQ(ErrorOf([&] { mc::MergeCampaigns({d}, dir.File("m_lib")); }),
            csv + ":1: header has no column \"allocation.method\" (not the runs.csv of this campaign)");
}

TEST(McTables, ResumeOfAJournalRowWithAValidHashButTooFewFieldsIsLocated) {
  const TempDir dir;
  std::string spec;
  const std::string d = RunSmallCampaign(dir, "d", &spec);
  const std::string journal = d + "/journal.txt";
  const std::string header = magsim_test::NonEmptyLines(magsim_test::ReadText(journal)).at(1);
  // Line 3 = run 0: cut to its first 3 fields and give it a correct hash, so it is no torn write.
  EditLine(journal, 3, [](const std::string& l) {
    const auto f = mc::SplitCsvLine(l.substr(0, l.rfind('\t')));
    const std::string row = f[0] + "," + f[1] + "," + f[2];
    return row + "\t" + mc::HashHex(row);
  });
  const std::string expected =
      journal + ":3: expected " + std::to_string(Columns(header)) + " columns, found 3";
  const CommandResult r = RunMagsim("mc " + ShellQuote(spec) + " --quiet --resume --output " + ShellQuote(d), dir);
  ExpectRefused(r, expected, "mc --resume");
  // The same as the last line of the journal: still no torn write, still an error.
  magsim_test::WriteText(journal, magsim_test::NonEmptyLines(magsim_test::ReadText(journal))[0] + "\n" + header +
                                      "\n" + "0,1,eq24\t" + mc::HashHex("0,1,eq24") + "\n");
  ExpectRefused(RunMagsim("mc " + ShellQuote(spec) + " --quiet --resume --output " + ShellQuote(d), dir),
                journal + ":3: expected " + std::to_string(Columns(header)) + " columns, found 3", "last line");
}

TEST(McTables, MergeRefusesASummaryWhoseRunCountIsOutOfRange) {
  const TempDir dir;
  const std::string d = RunSmallCampaign(dir, "d");
  const std::string summary = d + "/summary.json";
  std::string text = magsim_test::ReadText(summary);
  const auto at = text.find("\"runs\": 3");
  ASSERT_NE(at, std::string::npos) << text;
  for (const std::string runs : {"0", "-1", "1000000000000000"}) {
    std::string t = text;
    t.replace(at, std::string("\"runs\": 3").size(), "\"runs\": " + runs);
    magsim_test::WriteText(summary, t);
    EXPECT_EQ(ErrorOf([&] { mc::MergeCampaigns({d}, dir.File("m")); }),
              summary + ": campaign.runs = " + runs + ": must be within [1, 10000000]");
  }
}

// ---------------------------------------------------------------------------------------------
// Class 2: products of counts (audit: 64 two-label grids overflowed the cell product to 0, then
// `index % 0` raised SIGFPE, exit 136; UBSan reported the signed overflow).

std::string GridSpec(const TempDir& dir, int grids) {
  std::string text = "base: " + kPaperConfig + "\nruns: 4\nseed: 1\nset: [duration_s=200]\ndispersions:\n";
  for (int i = 0; i < grids; ++i) {
    text += "  - name: g" + std::to_string(i) +
            "\n    grid: [{label: a, set: {orbit.raan_deg: 0}}, {label: b, set: {orbit.raan_deg: 0}}]\n";
  }
  // The groups all set the same key: that is allowed (they agree), and keeps the probes cheap.
  return dir.Write("grid.yaml", text);
}

TEST(CountProducts, SixtyFourTwoLabelGridsAreRefusedAtTheEntryThatExceedsTheLimit) {
  const TempDir dir;
  const std::string spec = GridSpec(dir, 64);
  // 2^23 = 8 388 608 cells fit in 10^7, 2^24 do not: the 24th grid (index 23, line 6 + 2·23) is blamed.
  const std::string expected = spec + ":52:5: g23: the full-factorial grid has more than 10000000 cells";
  EXPECT_EQ(ErrorOf([&] { mc::LoadCampaignSpec(spec); }).rfind(expected, 0), 0u)
      << ErrorOf([&] { mc::LoadCampaignSpec(spec); });
  const CommandResult r = RunMagsim("mc " + ShellQuote(spec) + " --quiet --output " + ShellQuote(dir.File("o")), dir);
  ExpectRefused(r, expected, "64 grids");
  EXPECT_FALSE(fs::exists(dir.File("o")));
  // 23 grids are fine and give 2^23 cells exactly.
  EXPECT_EQ(mc::LoadCampaignSpec(GridSpec(dir, 23)).GridCells(), 8388608);
}

TEST(CountProducts, ShardsRunsAndStepCountsOutOfRangeAreRefused) {
  const TempDir dir;
  std::string spec;
  RunSmallCampaign(dir, "d", &spec);
  const std::string out = " --quiet --output " + ShellQuote(dir.File("o"));
  // --shard N near 2^63 made `index += N` overflow.
  ExpectRefused(RunMagsim("mc " + ShellQuote(spec) + " --shard 1/9223372036854775807" + out, dir),
                "--shard \"1/9223372036854775807\": expected K/N with 0 ≤ K < N ≤ 10000000", "huge shard");
  // `--runs 0` used to mean "the file's runs"; given is given.
  ExpectRefused(RunMagsim("mc " + ShellQuote(spec) + " --runs 0" + out, dir),
                "--runs 0: must be a whole number in [1, 10000000]", "--runs 0");
  EXPECT_FALSE(fs::exists(dir.File("o")));
  // duration_s / step_s above 2^53 cannot be an exact step count (it was a double → long long cast).
  EXPECT_TRUE(Contains(ErrorOf([] { LoadScenarioConfig(kPaperConfig, {"step_s=1e-300", "duration_s=1e8"}); }),
                       "duration_s = 1e8: must be a whole multiple of step_s"));
}

// ---------------------------------------------------------------------------------------------
// Class 3: non-finite numbers in outputs with exit 0 (audit: `magsim field` printed -nan for an
// altitude of 1e152 km or a radius of 1e-20 km and inf for 1e-8 km; a 1e308 SHC coefficient gave inf;
// `.inf` wheel momentum and 1e300 gains wrote inf into logs and summaries).

CommandResult RunFieldCsv(const TempDir& dir, const std::string& args, const std::string& csv) {
  const std::string in = dir.Write("in.csv", csv);
  return RunMagsim("field " + args + " --input " + ShellQuote(in), dir);
}

TEST(FiniteOutputs, FieldPointsOutsideTheDocumentedShellAreRefused) {
  const TempDir dir;
  const std::string model = "--model " + ShellQuote(magsim_test::DataFile("igrf/IGRF14.SHC"));
  const std::string in = dir.File("in.csv");
  const std::string geodetic = "km (height above the WGS-84 ellipsoid)";
  const std::string geocentric = "km (distance from the Earth's centre)";
  for (const auto& [row, rule] : std::vector<std::pair<std::string, std::string>>{
           {"2020.5,10,20,1e152", "altitude_km = 1e152: must be within [-1000, 40000] " + geodetic},
           {"2020.5,10,20,40000.001", "altitude_km = 40000.001: must be within [-1000, 40000] " + geodetic},
           {"2020.5,10,20,-1000.5", "altitude_km = -1000.5: must be within [-1000, 40000] " + geodetic},
           {"1e300,10,20,500", "decimal_year = 1e300: must be within [1000, 3000]"}}) {
    ExpectRefused(RunFieldCsv(dir, model + " --allow-outside-validity", std::string(kGeodeticHeader) + "\n" + row + "\n"),
                  in + ":2: " + rule, row);
  }
  for (const auto& [row, rule] : std::vector<std::pair<std::string, std::string>>{
           {"2020.5,10,20,1e-20", "radius_km = 1e-20: must be within [5371.2, 46378.137] " + geocentric},
           {"2020.5,10,20,1e-8", "radius_km = 1e-8: must be within [5371.2, 46378.137] " + geocentric}}) {
    ExpectRefused(RunFieldCsv(dir, model + " --coords geocentric", std::string(kGeocentricHeader) + "\n" + row + "\n"),
                  in + ":2: " + rule, row);
  }
  // The ends of the shell themselves are evaluated, and every number is finite.
  const CommandResult ok = RunFieldCsv(
      dir, model, std::string(kGeodeticHeader) + "\n2020.5,90,0,-1000\n2020.5,-90,0,40000\n2020.5,0,0,0\n");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  for (const std::string& line : magsim_test::NonEmptyLines(ok.out)) {
    EXPECT_FALSE(Contains(line, "nan") || Contains(line, "inf")) << line;
  }
}

TEST(FiniteOutputs, CoefficientFilesWithHugeValuesOrEpochsAreRefusedAtTheLine) {
  const TempDir dir;
  // SHC: the g(1,0) row's first value becomes 1e308 (it was accepted and gave inf).
  auto lines = magsim_test::SplitLinesKeepEnds(magsim_test::ReadText(magsim_test::DataFile("igrf/IGRF14.SHC")));
  const int g10 = magsim_test::FindCoefficientLine(lines, 1, 0);
  {
    auto tokens = magsim_test::Tokens(lines[g10 - 1]);
    auto mutated = lines;
    tokens[2] = "1e308";
    mutated[g10 - 1] = magsim_test::RebuildLine(tokens, magsim_test::LineEnd(lines[g10 - 1]));
    const std::string path = dir.Write("huge.shc", magsim_test::JoinLines(mutated));
    ExpectRefused(RunFieldCsv(dir, "--model " + ShellQuote(path), std::string(kGeodeticHeader) + "\n2020.5,0,0,0\n"),
                  path + ":" + std::to_string(g10) + ": a coefficient = 1e308: |value| must be ≤ 1e6 nT", "SHC 1e308");
  }
  // COF: a secular variation of 1e300 nT/yr and an epoch of 1e9.
  auto cof = magsim_test::SplitLinesKeepEnds(magsim_test::ReadText(magsim_test::DataFile("wmm/WMM2020.COF")));
  {
    auto mutated = cof;
    const int row = magsim_test::FindCoefficientLine(cof, 1, 1);
    auto tokens = magsim_test::Tokens(cof[row - 1]);
    tokens[4] = "1e300";
    mutated[row - 1] = magsim_test::RebuildLine(tokens, magsim_test::LineEnd(cof[row - 1]));
    const std::string path = dir.Write("sv.cof", magsim_test::JoinLines(mutated));
    ExpectRefused(RunFieldCsv(dir, "--model " + ShellQuote(path), std::string(kGeodeticHeader) + "\n2020.5,0,0,0\n"),
                  path + ":" + std::to_string(row) + ": gdot = 1e300: |value| must be ≤ 1e5 nT/yr", "COF gdot");
    mutated = cof;
    auto header = magsim_test::Tokens(cof[0]);
    header[0] = "1e9";
    mutated[0] = magsim_test::RebuildLine(header, magsim_test::LineEnd(cof[0]));
    const std::string epoch = dir.Write("epoch.cof", magsim_test::JoinLines(mutated));
    ExpectRefused(RunFieldCsv(dir, "--model " + ShellQuote(epoch), std::string(kGeodeticHeader) + "\n2020.5,0,0,0\n"),
                  epoch + ":1: the epoch = 1e9: must be a decimal year within [1000, 3000]", "COF epoch");
  }
}

TEST(FiniteOutputs, NonFiniteOrHugeScenarioNumbersAreRefusedAtTheKey) {
  for (const auto& [set, rule] : std::vector<std::pair<std::string, std::string>>{
           {"spacecraft.initial_wheel_momentum_Nms=.inf",
            "spacecraft.initial_wheel_momentum_Nms = .inf: must be finite"},
           {"controller.roll.P=1e300", "controller.roll.P = 1e300: must be within [0, 1e6] N·m/rad"},
           {"controller.yaw.D_s=.inf", "controller.yaw.D_s = .inf: must be within [0, 1e6] s"},
           {"controller.pitch.N_rad_s=1e7", "controller.pitch.N_rad_s = 1e7: must be within (0, 1e6] rad/s"},
           {"spacecraft.inertia_scale=1e300", "spacecraft.inertia_scale = 1e300: must be within (0, 1000]"}}) {
    const std::string flag = set;  // clang 14 cannot capture a structured binding in a lambda
    EXPECT_EQ(ErrorOf([&] { LoadScenarioConfig(kPaperConfig, {flag}); }), "--set " + set + ": " + rule);
  }
}

// A loop driven to divergence by the largest allowed gains, with the rate bound off, stops with status non_finite: its log
// and the summaries hold only finite numbers (the ideal loop's Bmodel columns are documented nan:
// it has no model).
TEST(FiniteOutputs, ADivergingLoopStopsBeforeWritingAnyNonFiniteNumber) {
  const TempDir dir;
  const std::string out = dir.File("run");
  std::string sets;
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    sets += std::string(" --set controller.") + axis + ".P=1e6 --set controller." + axis +
            ".D_s=1e6 --set controller." + axis + ".N_rad_s=1e6";
  }
  const CommandResult r = RunMagsim("run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=200 --set " +
                                        "output.log_interval_s=0.5 --set metrics.max_rate_deg_s=.inf" + sets +
                                        " --output " + ShellQuote(out),
                                    dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = magsim_test::ReadText(out + "/summary.json");
  EXPECT_TRUE(Contains(summary, "\"status\": \"non_finite\"")) << summary;
  EXPECT_TRUE(Contains(summary, "became non-finite at t = ")) << summary;
  for (const char* f : {"summary.csv", "dipole.csv", "igrf.csv", "ideal.csv"}) {
    const auto lines = magsim_test::NonEmptyLines(magsim_test::ReadText(out + "/" + f));
    ASSERT_FALSE(lines.empty()) << f;
    const auto names = magsim_test::SplitCsv(lines[0]);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const auto cells = magsim_test::SplitCsv(lines[i]);
      ASSERT_EQ(cells.size(), names.size()) << f << ":" << i + 1;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const bool documented_nan = std::string(f) == "ideal.csv" && names[c].rfind("Bmodel_", 0) == 0;
        if (documented_nan) {
          EXPECT_EQ(cells[c], "nan") << f << ":" << i + 1 << " " << names[c];
        } else {
          EXPECT_FALSE(Contains(cells[c], "nan") || Contains(cells[c], "inf")) << f << ":" << i + 1 << " " << names[c];
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Class 4: silent misreading (audit: log_interval_s = control_period_s = 2147483648.5 were cast to
// int and ran every step / at 0.5 s; duplicate YAML keys took the first; `--log-runs` outside the
// campaign was ignored).

TEST(ExactCounts, StepsPerSampleAreExact64BitIntegers) {
  const ScenarioConfig c = LoadScenarioConfig(
      kPaperConfig, {"controller.control_period_s=2147483648.5", "output.log_interval_s=2147483648.5"});
  EXPECT_EQ(c.StepsPerControlSample(), 4294967297LL);  // 2147483648.5 / 0.5, exactly
  EXPECT_EQ(c.StepsPerLogSample(), 4294967297LL);
  const ScenarioConfig two31 = LoadScenarioConfig(kPaperConfig, {"output.log_interval_s=1073741824"});
  EXPECT_EQ(two31.StepsPerLogSample(), 2147483648LL);  // 2^31 steps: accepted, not rejected as negative
  // Not a whole multiple by 0.2 s: refused, not rounded to the nearest step count.
  EXPECT_TRUE(Contains(ErrorOf([] { LoadScenarioConfig(kPaperConfig, {"controller.control_period_s=2147483648.7"}); }),
                       "controller.control_period_s = 2147483648.7: must be 0 (= step_s) or a positive whole multiple"));
  // summary.json's echo is the period that runs.
  const TempDir dir;
  const CommandResult r = RunMagsim("run " + ShellQuote(kPaperConfig) +
                                        " --check --set controller.control_period_s=2147483648.5",
                                    dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "\"control_period_s\": 2147483648.5")) << r.out;
}

TEST(ExactCounts, DuplicateYamlKeysAreAnErrorNamingBothLines) {
  const TempDir dir;
  std::string text = magsim_test::ReadText(kPaperConfig);
  // A second top-level duration_s, a second key inside a nested section, and one in the mc file.
  const std::string top = dir.Write("top.yaml", text + "duration_s: 600\n");
  const int top_line = static_cast<int>(magsim_test::SplitLinesKeepEnds(text).size()) + 1;
  const std::string message = ErrorOf([&] { LoadScenarioConfig(top); });
  EXPECT_EQ(message.rfind(top + ":" + std::to_string(top_line) + ":1: duration_s: duplicate key (first at line ", 0),
            0u)
      << message;
  const std::string nested = dir.Write("nested.yaml", "a:\n  b: 1\n  c: 2\n  b: 3\n");
  EXPECT_EQ(ErrorOf([&] { LoadScenarioConfig(nested); }),
            nested + ":4:3: a.b: duplicate key (first at line 2:3); give each key once");
  const std::string mc = dir.Write("mc.yaml", "base: " + kPaperConfig + "\nruns: 2\nseed: 1\nruns: 3\n");
  EXPECT_EQ(ErrorOf([&] { mc::LoadCampaignSpec(mc); }),
            mc + ":4:1: runs: duplicate key (first at line 2:1); give each key once");
  ExpectRefused(RunMagsim("run " + ShellQuote(nested) + " --check", dir), nested + ":4:3: a.b: duplicate key",
                "run --check");
}

TEST(ExactCounts, LogRunsOutsideTheCampaignAreAnError) {
  const TempDir dir;
  std::string spec;
  RunSmallCampaign(dir, "d", &spec);
  for (const std::string index : {"3", "1000000"}) {
    const CommandResult r = RunMagsim(
        "mc " + ShellQuote(spec) + " --quiet --log-runs 1," + index + " --output " + ShellQuote(dir.File("o")), dir);
    ExpectRefused(r, "--log-runs " + index + ": not a run of this campaign (runs 0 to 2)", index);
    EXPECT_FALSE(fs::exists(dir.File("o")));
  }
}

// ---------------------------------------------------------------------------------------------
// Class 5: unbounded work and memory (audit: `--recommend-degree --step-s 1e-9` and `mc --runs 1e15`
// ended in std::bad_alloc, exit 3; an SHC header claiming 10^6 epochs took 1.75 GB).

TEST(BoundedWork, CountsAreCheckedBeforeAnythingIsAllocated) {
  const TempDir dir;
  const std::string model = "--model " + ShellQuote(magsim_test::DataFile("igrf/IGRF14.SHC"));
  ExpectRefused(RunMagsim("field " + model + " --recommend-degree --max-error-nT 10 --step-s 1e-9", dir),
                "samples along the orbit; at most 1e6", "recommend-degree");
  std::string spec;
  RunSmallCampaign(dir, "d", &spec);
  for (const std::string runs : {"1e15", "1000000000000000", "10000001"}) {
    const CommandResult r =
        RunMagsim("mc " + ShellQuote(spec) + " --quiet --runs " + runs + " --output " + ShellQuote(dir.File("o")), dir);
    EXPECT_EQ(r.exit_code, 2) << runs << " " << r.err;
    EXPECT_TRUE(Contains(r.err, "--runs")) << r.err;
    EXPECT_FALSE(fs::exists(dir.File("o"))) << runs;  // no journal left behind
  }
  ExpectRefused(RunMagsim("mc " + ShellQuote(spec) + " --quiet --threads 100000 --output " + ShellQuote(dir.File("o")),
                          dir),
                "--threads 100000: must be within [0, 1024]", "threads");
  // SHC header claiming 10^6 epochs: refused at line 1, before the epoch line is read.
  const std::string shc = dir.Write("epochs.shc", "1 1 1000000 2 1 1900 2000\n1900 1910\n1 0 1 2\n1 1 1 2\n1 -1 1 2\n");
  ExpectRefused(RunFieldCsv(dir, "--model " + ShellQuote(shc), std::string(kGeodeticHeader) + "\n1905,0,0,0\n"),
                shc + ":1: ntimes must be within [1, 1000], found 1000000", "SHC ntimes");
}

// ---------------------------------------------------------------------------------------------
// Class 6: unlocated or unusable messages.

TEST(LocatedMessages, ConfigurationDirectoriesAndParseErrorsExitWith2) {
  const TempDir dir;
  const std::string d = dir.path().string();
  ExpectRefused(RunMagsim("run " + ShellQuote(d) + " --check", dir), d + ": is a directory, not a file", "run dir");
  ExpectRefused(RunMagsim("mc " + ShellQuote(d) + " --output " + ShellQuote(dir.File("o")), dir),
                d + ": is a directory, not a file", "mc dir");
  ExpectRefused(RunMagsim("study " + ShellQuote(d), dir), d + ": is a directory, not a file", "study dir");
  // CLI11's own codes (105 for a failed check, 106 for a bad number) become 2.
  const std::string model = "--model " + ShellQuote(magsim_test::DataFile("igrf/IGRF14.SHC"));
  for (const std::string& args : std::vector<std::string>{"field " + model + " --coords bogus", "field " + model + " --degree abc",
                                 "field " + model + " --no-such-flag", "mc --threads x", "run"}) {
    const CommandResult r = RunMagsim(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_EQ(RunMagsim("--help", dir).exit_code, 0);
  EXPECT_EQ(RunMagsim("--version", dir).exit_code, 0);
}

TEST(LocatedMessages, ModelDegreeInertiaAndOrbitErrorsNameTheKeyOrFlag) {
  const TempDir dir;
  const std::string shc = magsim_test::DataFile("igrf/IGRF14.SHC");
  const std::string csv = std::string(kGeodeticHeader) + "\n2020.5,0,0,0\n";
  ExpectRefused(RunFieldCsv(dir, "--model " + ShellQuote(shc) + " --degree 14", csv),
                "--degree 14: degree = 14: must be between 1 and the file's maximum degree 13", "--degree 14");
  ExpectRefused(RunFieldCsv(dir, "--model NOPE", csv), "--model NOPE: model \"NOPE\": no coefficient file found",
                "--model NOPE");
  // In a scenario: the key (and, for an override, the flag).
  EXPECT_EQ(ErrorOf([] { LoadScenarioConfig(kPaperConfig, {"field.truth.model=NOPE"}); })
                .rfind("--set field.truth.model=NOPE: field.truth.model = NOPE: model \"NOPE\": no coefficient file", 0),
            0u);
  const std::string wmm = magsim_test::DataFile("wmm/WMM2015.COF");
  const std::string degree = ErrorOf([&] {
    LoadScenarioConfig(kPaperConfig, {"field.truth.kind=degree", "field.truth.degree=13", "field.truth.model=" + wmm});
  });
  EXPECT_TRUE(Contains(degree, "field.truth.degree = 13: needs degree 13, above the maximum degree 12 of " + wmm))
      << degree;
  const std::string inertia = ErrorOf(
      [] { LoadScenarioConfig(kPaperConfig, {"spacecraft.inertia_kgm2=[[1, 2, 0], [2, 1, 0], [0, 0, 1]]"}); });
  EXPECT_EQ(inertia.rfind("--set spacecraft.inertia_kgm2=[[1, 2, 0], [2, 1, 0], [0, 0, 1]]: spacecraft.inertia_kgm2 = ",
                          0),
            0u)
      << inertia;
  EXPECT_TRUE(Contains(inertia, ": must be positive definite")) << inertia;
  const std::string sso = ErrorOf([] { LoadScenarioConfig(kPaperConfig, {"orbit.altitude_km=8000"}); });
  EXPECT_TRUE(Contains(sso, "orbit.altitude_km = 8000: no sun-synchronous circular orbit exists at this altitude"))
      << sso;
}

TEST(LocatedMessages, SurfaceAndAtmosphereKeysExitWith2NamingTheKey) {
  const TempDir dir;
  const std::string run = "run " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/cubesat_3u_disturbances.yaml") + " --check ";
  ExpectRefused(RunMagsim(run + "--set spacecraft.box.specular=0.9", dir),
                "spacecraft.box.diffuse = 0.2: specular + diffuse must not exceed 1", "box reflectivities");
  ExpectRefused(RunMagsim(run + "--set environment.atmosphere=jacchia", dir),
                "environment.atmosphere = jacchia: must be one of exponential, harris_priester, constant", "atmosphere word");
  ExpectRefused(RunMagsim(run + "--set spacecraft.box=null", dir),
                "disturbances.aerodynamic = true: needs the spacecraft's outer surface", "no facets");
  ExpectRefused(RunMagsim(run + "--set spacecraft.box=null --set " +
                              ShellQuote("spacecraft.surfaces=[{area_m2: 0.01, normal_B: [0.7, 0.7, 0], cp_B_m: [0, 0, 0]}]"),
                          dir),
                "spacecraft.surfaces[0].normal_B = ", "normal not unit");
  ExpectRefused(RunMagsim(run + "--set spacecraft.box=null --set " +
                              ShellQuote("spacecraft.surfaces=[{area_m2: -1, normal_B: [1, 0, 0], cp_B_m: [0, 0, 0]}]"),
                          dir),
                "spacecraft.surfaces[0].area_m2 = -1: must be within (0, 100] m²", "negative area");
}

TEST(LocatedMessages, PointingLawAndAllocationKeysExitWith2NamingTheKey) {
  const TempDir dir;
  const std::string run = "run " + ShellQuote(kPaperConfig) + " --check ";
  const std::string q = "--set controller.law=quaternion_pd ";
  ExpectRefused(RunMagsim(run + "--set controller.law=bdot", dir),
                "controller.law = bdot: must be a pointing law (pd, quaternion_pd or momentum_bias)", "detumbling law without modes");
  ExpectRefused(RunMagsim(run + "--set controller.law=lqr", dir), "controller.law = lqr: must be one of bdot, pd, quaternion_pd, spin_up, momentum_bias",
                "unknown law");
  ExpectRefused(RunMagsim(run + "--set quaternion_pd.k_1_s2=1e-4", dir),
                "quaternion_pd: is used only with controller.law or a mode with law: quaternion_pd", "section without its law");
  ExpectRefused(RunMagsim(run + q + "--set quaternion_pd.k_1_s2=2", dir), "quaternion_pd.k_1_s2 = 2: must be within (0, 1]",
                "gain out of range");
  ExpectRefused(RunMagsim(run + q + "--set quaternion_pd.K_Nm=[1,1,1]", dir),
                "quaternion_pd.K_Nm: is used only with quaternion_pd.gains: per_axis", "gain of another form");
  ExpectRefused(RunMagsim(run + q + "--set quaternion_pd.target=inertial", dir),
                "quaternion_pd.inertial_attitude_deg = (empty): is required for target: inertial", "inertial without attitude");
  ExpectRefused(RunMagsim(run + q + "--set quaternion_pd.target=inertial --set quaternion_pd.inertial_attitude_deg=[0,95,0]", dir),
                "quaternion_pd.inertial_attitude_deg = [0, 95, 0]: pitch (the second angle) must be within ±90°", "pitch");
  ExpectRefused(RunMagsim(run + "--set allocation.limit_rods=maybe", dir), "allocation.limit_rods = maybe: must be true or false",
                "limit_rods word");
  ExpectRefused(RunMagsim(run + "--set allocation.method=dump", dir),
                "allocation.method = dump: must be one of eq24, least_squares, cross_product, perpendicular", "method word");
  ExpectRefused(RunMagsim("run " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/detumble_then_point.yaml") +
                              " --check --set controller.law=quaternion_pd",
                          dir),
                "controller.law = quaternion_pd: applies only to a run without `modes`", "law beside modes");
}

TEST(LocatedMessages, MagnetorquerOnlyKeysExitWith2NamingTheKey) {
  const TempDir dir;
  const std::string run =
      "run " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/cubesat_magnetic_only.yaml") + " --check ";
  ExpectRefused(RunMagsim(run + "--set allocation.method=eq24", dir),
                "allocation.method = eq24: a spacecraft without a wheel (actuators.wheel.present: false) needs perpendicular",
                "wheel-closing allocation without a wheel");
  ExpectRefused(RunMagsim(run + "--set actuators.wheel.max_torque_Nm=1", dir),
                "actuators.wheel.max_torque_Nm: is used only with actuators.wheel.present: true", "limit of an absent wheel");
  ExpectRefused(RunMagsim(run + "--set spacecraft.initial_wheel_momentum_Nms=0.1", dir),
                "spacecraft.initial_wheel_momentum_Nms = 0.1: must be 0 without a wheel", "momentum of an absent wheel");
  ExpectRefused(RunMagsim(run + "--set unloading.gain_per_s=1e-3", dir),
                "there is no wheel to unload (actuators.wheel.present: false)", "unloading without a wheel");
  ExpectRefused(RunMagsim(run + "--set actuators.wheel.present=maybe", dir),
                "actuators.wheel.present = maybe: must be true or false", "present word");
}

TEST(LocatedMessages, MomentumBiasAcquisitionKeysExitWith2NamingTheKey) {
  const TempDir dir;
  const std::string run =
      "run " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/momentum_bias_acquisition.yaml") + " --check ";
  // The shipped sequence with the spin-up mode's exit replaced.
  const auto modes = [](const std::string& spin_up_exit, const std::string& last = "{name: p, law: momentum_bias}") {
    return "--set " + ShellQuote("modes=[{name: d, law: bdot, exit: {rate_below_deg_s: 0.3}}, {name: s, law: spin_up, exit: " +
                                 spin_up_exit + "}, " + last + "]");
  };
  ExpectRefused(RunMagsim(run + "--set spin_up.gain_1_s=20", dir), "spin_up.gain_1_s = 20: must be within (0, 10] 1/s", "spin-up gain");
  ExpectRefused(RunMagsim(run + "--set spin_up.bias_momentum_Nms=0.1", dir),
                "spin_up.bias_momentum_Nms = 0.1: must be within [-100, -1e-6] N·m·s", "positive bias");
  ExpectRefused(RunMagsim(run + "--set momentum_bias.bias_momentum_Nms=-0.2", dir),
                "momentum_bias.bias_momentum_Nms = -0.2: must equal spin_up.bias_momentum_Nms", "two biases");
  ExpectRefused(RunMagsim(run + "--set momentum_bias.nutation_damping_Nms_rad=0.001", dir),
                "momentum_bias.nutation_damping_Nms_rad = 0.001: must exceed 2 σ I_x I_z / (I_x + I_z) = 0.00177778", "gain condition");
  ExpectRefused(RunMagsim(run + "--set momentum_bias.precession_rate_1_s=0.2", dir),
                "momentum_bias.precession_rate_1_s = 0.2: must be within [0, 0.1] 1/s", "precession rate");
  ExpectRefused(RunMagsim(run + "--set actuators.wheel.max_momentum_Nms=0.05 --set unloading.target_momentum_Nms=0", dir),
                "momentum_bias_acquisition.yaml:52:22: spin_up.bias_momentum_Nms = -0.1: must be within actuators.wheel.max_momentum_Nms",
                "bias beyond the wheel");
  ExpectRefused(RunMagsim(run + "--set allocation.method=perpendicular", dir),
                "allocation.method = perpendicular: must command the wheel", "allocation without the wheel");
  ExpectRefused(RunMagsim(run + modes("{wheel_at_bias: {tolerance_fraction: 0.9}}"), dir),
                "modes[1].exit.wheel_at_bias.tolerance_fraction = 0.9: must be within (0, 0.5]", "tolerance");
  ExpectRefused(RunMagsim(run + modes("{wheel_at_bias: {for_s: 1.5}}"), dir),
                "modes[1].exit.wheel_at_bias.for_s = 1.5: must be a whole multiple of the control period", "hold off the grid");
  ExpectRefused(RunMagsim(run + modes("{wheel_at_bias: {}, rate_below_deg_s: 1}"), dir),
                "modes[1].exit.rate_below_deg_s: is used only with modes[].exit without wheel_at_bias or nadir_captured",
                "rate key beside another exit");
  ExpectRefused(RunMagsim(run + modes("{wheel_at_bias: {}, nadir_captured: {pointing_deg: 5, rate_below_deg_s: 0.1}}"), dir),
                "give one exit condition (wheel_at_bias or nadir_captured)", "two exits");
  ExpectRefused(RunMagsim(run + modes("{nadir_captured: {rate_below_deg_s: 0.1}}"), dir),
                "modes[1].exit.nadir_captured.pointing_deg = (empty): is required", "capture without its angle");
  ExpectRefused(RunMagsim(run + modes("{nadir_captured: {pointing_deg: 200, rate_below_deg_s: 0.1}}"), dir),
                "modes[1].exit.nadir_captured.pointing_deg = 200: must be within (0, 180] °", "capture angle");
  ExpectRefused(RunMagsim(run + "--set " + ShellQuote("modes=[{name: d, law: bdot, exit: {wheel_at_bias: {}}}, {name: p, law: momentum_bias}]") +
                              " --set spin_up=null",
                          dir),
                "modes[0].exit.wheel_at_bias = {}: ends a spin-up: the mode's law must be spin_up", "wheel exit on a bdot mode");
  ExpectRefused(RunMagsim(run + "--set " + ShellQuote("modes=[{name: d, law: bdot, exit: {rate_below_deg_s: 0.3}}, {name: p, law: momentum_bias}]"),
                          dir),
                "spin_up: is used only with a mode with law: spin_up", "section without its law");
}

TEST(LocatedMessages, LongValuesAreQuotedToAbout80Bytes) {
  // The helper: cut at 80 bytes on a UTF-8 boundary, the full size said, control bytes shown as '?'.
  EXPECT_EQ(QuoteForMessage("abc"), "\"abc\"");
  EXPECT_EQ(QuoteForMessage(std::string(100, 'x')), "\"" + std::string(80, 'x') + "\"… (100 bytes)");
  EXPECT_EQ(ClipForMessage(std::string(79, 'x') + "é"), std::string(79, 'x') + "… (81 bytes)");  // é is 2 bytes
  EXPECT_EQ(ClipForMessage("a\tb\x1b"), "a?b?");
  // A 20 MB bad CSV cell: the message stays short and says how long the cell was.
  const TempDir dir;
  const std::string cell(20'000'000, '7');
  const CommandResult r =
      RunFieldCsv(dir, "--model " + ShellQuote(magsim_test::DataFile("igrf/IGRF14.SHC")),
                  std::string(kGeodeticHeader) + "\n2020.5,0,0," + cell + "x\n");
  ExpectRefused(r, "altitude_km = \"" + cell.substr(0, 80) + "\"… (20000001 bytes): not a finite number", "20 MB cell");
  EXPECT_LT(r.err.size(), 400u);
  // A long YAML value and a long --set flag.
  const std::string long_value(5000, 'q');
  const std::string yaml = ErrorOf([&] { LoadScenarioConfig(kPaperConfig, {"allocation.method=" + long_value}); });
  EXPECT_LT(yaml.size(), 400u) << yaml;
  EXPECT_TRUE(Contains(yaml, "(5018 bytes)")) << yaml;
}

}  // namespace
}  // namespace magsim
