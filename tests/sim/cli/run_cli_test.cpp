// `magsim run` through the built binary: exit statuses, where the output goes, and that a check or
// a refused configuration writes nothing. Truth: the CLI contract in the README ("magsim run").
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using magsim_test::RunMagsim;
using magsim_test::ShellQuote;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

TEST(RunCli, CheckPrintsTheResolvedScenarioAndWritesNothing) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "out";
  const auto r = RunMagsim("run " + ShellQuote(kPaperConfig) + " --check --set orbit.raan_deg=30 --output " +
                               ShellQuote(out.string()),
                           dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Configured angles echo as typed, not as rad·180/π (30 → 29.999999999999996, −3 → −3.0000000000000004).
  EXPECT_NE(r.out.find("\"raan_deg\": 30,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"roll_deg\": 5,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"yaw_deg\": -3\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"truth_model_file\": "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("IGRF12.SHC"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCli, RefusedConfigurationExitsWith2AndWritesNothing) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "out";
  for (const std::string set : {"orbit.altitude_km=-5", "epoch=2031-01-01T00:00:00Z", "no_such_key=1"}) {
    for (const std::string check : {"", " --check"}) {
      const auto r = RunMagsim("run " + ShellQuote(kPaperConfig) + check + " --set " + ShellQuote(set) +
                                   " --output " + ShellQuote(out.string()),
                               dir);
      EXPECT_EQ(r.exit_code, 2) << set << check;
      EXPECT_NE(r.err.find("magsim: error: "), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_FALSE(fs::exists(out)) << set << check;
    }
  }
}

TEST(RunCli, QuietRunPrintsNothingAndWritesItsFiles) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "out";
  const auto r = RunMagsim("run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=100 --output " +
                               ShellQuote(out.string()),
                           dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* f : {"ideal.csv", "dipole.csv", "igrf.csv", "summary.json", "summary.csv"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
}

}  // namespace
