// Whole-directory replacement, stale temporaries and signals (sim/io/output_directory.hpp,
// sim/io/signal_cleanup.hpp). Truth: directory listings and file contents compared
// with what each side wrote, inode numbers (hard links), and the exit status a shell gives a job
// killed by a signal (128 + 2, 128 + 15).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <thread>

#include "core/input_error.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/io/signal_cleanup.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::ReadText;
using magsim_test::ShellQuote;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

// File name → content of every regular file in `dir` (recursively); empty for a missing directory.
std::map<std::string, std::string> Contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadText(e.path().string());
  }
  return files;
}

// Names of the entries of `dir` that have magsim's temporary pattern.
std::vector<std::string> Temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    long pid = 0;
    if (ParseTemporaryName(e.path().filename().string(), &pid)) found.push_back(e.path().string());
  }
  return found;
}

// A pid that belonged to a process that has exited (a child that was reaped).
long DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

struct StopHere {};

TEST(OutputDirectory, TemporaryNamePattern) {
  long pid = 0;
  EXPECT_TRUE(ParseTemporaryName("ideal.csv.tmp.1234", &pid));
  EXPECT_EQ(pid, 1234);
  EXPECT_TRUE(ParseTemporaryName(".run.0.tmp.77", &pid));
  EXPECT_EQ(pid, 77);
  EXPECT_FALSE(ParseTemporaryName("notes.tmp", &pid));
  EXPECT_FALSE(ParseTemporaryName("notes.tmp.", &pid));
  EXPECT_FALSE(ParseTemporaryName("notes.tmp.12a", &pid));
  EXPECT_FALSE(ParseTemporaryName(".tmp.12", &pid));
  EXPECT_FALSE(ParseTemporaryName("summary.json", &pid));
}

// Truth: the listing. Only temporaries of dead processes go; this process's, a live process's
// (pid 1) and names outside the pattern stay.
TEST(OutputDirectory, SweepRemovesOnlyTemporariesOfDeadProcesses) {
  const magsim_test::TempDir dir;
  const std::string dead = std::to_string(DeadPid());
  dir.Write("ideal.csv.tmp." + dead, "half a log");
  dir.Write(".run.0.tmp." + dead + "/ideal.csv", "a staged log");
  dir.Write("mine.tmp." + std::to_string(::getpid()), "in use by this process");
  dir.Write("init.tmp.1", "pid 1 is alive");
  dir.Write("notes.tmp", "not the pattern");
  dir.Write("notes.tmp.x1", "not the pattern");
  const std::vector<std::string> removed = RemoveStaleTemporaries(dir.path());
  const std::vector<std::string> expected = {dir.File(".run.0.tmp." + dead), dir.File("ideal.csv.tmp." + dead)};
  EXPECT_EQ(removed, expected);
  const std::vector<std::string> entries = dir.Entries();
  EXPECT_EQ(std::set<std::string>(entries.begin(), entries.end()),
            (std::set<std::string>{"mine.tmp." + std::to_string(::getpid()), "init.tmp.1", "notes.tmp", "notes.tmp.x1"}));
  // A prefix limits the sweep to one output's temporaries.
  dir.Write("a.tmp." + dead, "");
  dir.Write("b.tmp." + dead, "");
  EXPECT_EQ(RemoveStaleTemporaries(dir.path(), "a."), std::vector<std::string>{dir.File("a.tmp." + dead)});
  EXPECT_TRUE(fs::exists(dir.File("b.tmp." + dead)));
}

// The swap, stopped after every rename it makes (where a kill could land), for both methods: the
// target is always wholly the old directory, wholly the new one, or (rename-aside only, between its
// two renames) absent with the old one intact aside — never a mix; and nothing is lost.
TEST(OutputDirectory, ASwapStoppedAnywhereNeverLeavesAMixedDirectory) {
  const std::map<std::string, std::string> old_files = {{"summary.json", "old summary"}, {"ideal.csv", "old log"},
                                                        {"dipole.csv", "old log 2"}};
  const std::map<std::string, std::string> new_files = {{"summary.json", "new summary"}, {"ideal.csv", "new log"}};
  for (SwapMethod method : {SwapMethod::kExchange, SwapMethod::kRenameAside}) {
    for (int stop_after = 1; stop_after <= 3; ++stop_after) {
      const magsim_test::TempDir dir;
      const fs::path target = dir.path() / "run", staged = dir.path() / ".run.0.tmp.1", aside = dir.path() / "aside";
      for (const auto& [name, text] : old_files) dir.Write("run/" + name, text);
      for (const auto& [name, text] : new_files) dir.Write(".run.0.tmp.1/" + name, text);
      int renames = 0;
      bool stopped = false;
      try {
        ReplaceDirectory(staged, target, aside, method, [&] {
          if (++renames == stop_after) throw StopHere{};
        });
      } catch (const StopHere&) {
        stopped = true;
      }
      const auto now = Contents(target);
      const bool whole = now == old_files || now == new_files || (method == SwapMethod::kRenameAside && now.empty());
      EXPECT_TRUE(whole) << "method " << static_cast<int>(method) << ", stopped after rename " << stop_after;
      // Nothing lost: the old and the new directory are each complete somewhere.
      std::vector<std::map<std::string, std::string>> places = {now, Contents(staged), Contents(aside)};
      EXPECT_NE(std::find(places.begin(), places.end(), old_files), places.end());
      EXPECT_NE(std::find(places.begin(), places.end(), new_files), places.end());
      if (!stopped) {
        EXPECT_EQ(now, new_files);
      }
    }
  }
}

// Truth: inode numbers and contents. What the new run does not write is carried over by hard
// links (no copy); what it writes replaces the old file; an abandoned staging changes nothing.
TEST(OutputDirectory, CommitCarriesOverOtherFilesAndAbandonLeavesTheOldDirectory) {
  const magsim_test::TempDir dir;
  const fs::path target = dir.path() / "out";
  const std::string notes = dir.Write("out/notes.txt", "mine");
  dir.Write("out/summary.json", "old");
  dir.Write("out/plots/run.png", "png");
  struct stat before {};
  ASSERT_EQ(::stat(notes.c_str(), &before), 0);
  {
    StagedOutputDirectory abandoned(target.string());
    magsim_test::WriteText(abandoned.path() + "/summary.json", "never");
  }
  EXPECT_EQ(ReadText((target / "summary.json").string()), "old");
  EXPECT_TRUE(Temporaries(dir.path()).empty());
  {
    StagedOutputDirectory staged(target.string());
    magsim_test::WriteText(staged.path() + "/summary.json", "new");
    EXPECT_EQ(staged.Commit(), (std::vector<std::string>{"notes.txt", "plots"}));
  }
  EXPECT_EQ(ReadText((target / "summary.json").string()), "new");
  EXPECT_EQ(ReadText((target / "plots/run.png").string()), "png");
  struct stat after {};
  ASSERT_EQ(::stat(notes.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out"});  // the old directory and staging are gone
}

TEST(OutputDirectory, AFileInTheWayIsAnError) {
  const magsim_test::TempDir dir;
  const std::string file = dir.Write("out", "a file");
  try {
    StagedOutputDirectory staged(file);
    FAIL() << "accepted a file as the output directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadText(file), "a file");
}

// The signal handler's removal (called directly here): registered files go, a registered staging
// directory goes with its files, and what was unregistered (committed) stays.
TEST(OutputDirectory, RegisteredTemporariesAreRemovedBySignalCleanup) {
  const magsim_test::TempDir dir;
  const std::string staging = (dir.path() / ".out.0.tmp.1").string();
  dir.Write(".out.0.tmp.1/ideal.csv", "log");
  const std::string loose = dir.Write("x.csv.tmp.1", "temp");
  const std::string kept = dir.Write("kept.csv.tmp.1", "renamed already");
  const int a = RegisterTemporary(staging, TemporaryKind::kFlatDirectory);
  const int b = RegisterTemporary(loose, TemporaryKind::kFile);
  const int c = RegisterTemporary(kept, TemporaryKind::kFile);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  ASSERT_GE(c, 0);
  UnregisterTemporary(c);
  RemoveRegisteredTemporaries();
  UnregisterTemporary(a);
  UnregisterTemporary(b);
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"kept.csv.tmp.1"});
}

// kill -9 in the middle of a run leaves its staging directory; the next run into the same --output
// removes it, and what an older version left (per-file `.csv.tmp.<pid>` inside the target) too.
TEST(OutputDirectory, KillDashNineMidRunThenANewRunLeavesNoStaleTemporaries) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "runs" / "paper";
  const std::string dead = std::to_string(DeadPid());
  dir.Write("runs/paper/ideal.csv.tmp." + dead, "what an older magsim left");
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(magsim_test::MagsimBinary().c_str(), "magsim", "run", kPaperConfig.c_str(), "--quiet", "--set",
            "duration_s=1e7", "--set", "output.log_interval_s=100", "--output", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the run is writing (its staging directory exists), then kill it hard.
  bool staging_seen = false;
  for (int i = 0; i < 200 && !staging_seen; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& e : fs::directory_iterator(dir.path() / "runs")) {
      if (e.path().filename().string().ends_with(".tmp." + std::to_string(child))) staging_seen = true;
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(staging_seen) << "the run never created its staging directory";
  ASSERT_FALSE(Temporaries(dir.path()).empty());

  const magsim_test::CommandResult r = magsim_test::RunMagsim(
      "run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=60 --output " + ShellQuote(out.string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Temporaries(dir.path()).empty());
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// SIGINT/SIGTERM while `magsim field --output` waits for its input: exit 130/143 and no file.
TEST(OutputDirectory, SignalDuringFieldOutputLeavesNothing) {
  for (const auto& [signal_name, expected_status] : {std::pair<std::string, int>{"INT", 130}, {"TERM", 143}}) {
    const magsim_test::TempDir dir;
    const std::string out = dir.File("B.csv");
    const std::string err = dir.File("err.txt");
    // `sleep` keeps stdin open without data, so the signal lands while the temporary exists.
    const std::string cmd = "sleep 3 | timeout --preserve-status -s " + signal_name + " 1 " +
                            ShellQuote(magsim_test::MagsimBinary()) + " field --model " +
                            ShellQuote(magsim_test::DataFile("wmm/WMM2015.COF")) + " --output " + ShellQuote(out) +
                            " 2>" + ShellQuote(err);
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), expected_status) << ReadText(err);
    EXPECT_EQ(dir.Entries(), std::vector<std::string>{"err.txt"}) << "the interrupted field command left a file";
  }
}

// A run stopped by SIGINT while replacing an earlier run's directory leaves that directory exactly
// as it was, and no staging directory.
TEST(OutputDirectory, InterruptedRunLeavesThePreviousDirectoryUntouched) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "paper";
  ASSERT_EQ(magsim_test::RunMagsim("run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=60 --output " +
                                       ShellQuote(out.string()),
                                   dir)
                .exit_code,
            0);
  const auto before = Contents(out);
  const magsim_test::CommandResult r = magsim_test::RunMagsim(
      "run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=1e7 --set output.log_interval_s=100 --output " +
          ShellQuote(out.string()),
      dir, "", "timeout --preserve-status -s INT 1");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(Contents(out), before);
  EXPECT_TRUE(Temporaries(dir.path()).empty());
}

}  // namespace
}  // namespace magsim
