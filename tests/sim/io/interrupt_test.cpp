// Ctrl-C (SIGINT) stops `magsim run` and `magsim mc` cleanly (sim/io/interrupt.hpp). Truth: the
// exit status a shell gives a job killed by SIGINT (128 + 2), the directory listing (nothing left
// of a run that was stopped; a campaign keeps its journal), and the messages the header promises.
// Its own executable: the interrupt flag is process-wide and cannot be reset.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "sim/io/interrupt.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/config/scenario_config.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::ShellQuote;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

// `magsim <args>` sent SIGINT after `after_s` seconds; returns its exit status and stderr.
std::pair<int, std::string> RunAndInterrupt(const std::string& args, const magsim_test::TempDir& dir, int after_s) {
  const magsim_test::CommandResult r =
      magsim_test::RunMagsim(args, dir, "", "timeout --preserve-status -s INT " + std::to_string(after_s));
  return {r.exit_code, r.err};
}

TEST(Interrupt, RunStopsWith130AndLeavesNothing) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "new" / "run";
  // 10⁷ s at 0.5 s steps takes ~20 s: the signal at 1 s always lands mid-run, with the log
  // writer busy (a row per 100 s keeps the temporaries small).
  const auto [status, err] = RunAndInterrupt("run " + ShellQuote(kPaperConfig) +
                                                 " --set duration_s=1e7 --set output.log_interval_s=100 --output " +
                                                 ShellQuote(out.string()),
                                             dir, 1);
  EXPECT_EQ(status, 130) << err;
  EXPECT_NE(err.find("interrupted by SIGINT: stopped at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("no output written"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir.path() / "new")) << "the stopped run left its directory or temporaries behind";
}

TEST(Interrupt, CampaignStopsWith130AndKeepsItsJournal) {
  const magsim_test::TempDir dir;
  const std::string spec = dir.Write("mc.yaml", "base: " + kPaperConfig +
                                                    "\nruns: 100000\nseed: 1\ndispersions:\n"
                                                    "  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}\n");
  const fs::path out = dir.path() / "campaign";
  const auto [status, err] = RunAndInterrupt(
      "mc " + ShellQuote(spec) + " --threads 2 --output " + ShellQuote(out.string()), dir, 2);
  EXPECT_EQ(status, 130) << err;
  EXPECT_NE(err.find("runs of the shard are in the journal; continue with --resume"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "journal.txt"));
  EXPECT_FALSE(fs::exists(out / "runs.csv")) << "an interrupted campaign wrote its final outputs";
}

// In-process: once the signal has arrived, RunAndWrite stops at its first check (step 0) with
// Interrupted, and the directory it created is gone.
TEST(Interrupt, RunAndWriteThrowsInterruptedOnceTheSignalHasArrived) {
  InstallInterruptHandlers();
  ASSERT_FALSE(InterruptRequested());
  std::raise(SIGINT);
  ASSERT_TRUE(InterruptRequested());
  EXPECT_EQ(InterruptSignal(), SIGINT);
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "new";
  EXPECT_THROW(RunAndWrite(LoadScenarioConfig(kPaperConfig, {"duration_s=600"}), out.string()), Interrupted);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace magsim
