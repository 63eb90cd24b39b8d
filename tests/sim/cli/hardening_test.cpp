// Hostile configurations, input files, output paths and signals (README "Guarantees"), one suite
// per class of defect, several inputs each, mostly through the built binary as a user would run it.
// Truth: the rules the README states (exit status 2 with file:line:col, 128 + the signal, what an
// output path may be, the node budget and the caps), the positions in the texts the tests write
// (an alias's line and column are counted here), file types and inode numbers from lstat(2), the
// bytes a regular-file run of the same command writes, and for orbits python3-sgp4 (see
// tests/orbits/orbit_shell_test.cpp).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "orbits/tle.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/yaml_document.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/run_row.hpp"
#include "sim/montecarlo/sampling.hpp"
#include "tests/support/test_support.hpp"
#include "tests/synthetic_tle.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using namespace magsim_test;  // the CLI-running helpers: RunMagsim, TempDir, ShellQuote, CommandResult …

const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kStudyConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/studies/inclination_sweep.yaml";

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Refused as bad input: status 2, `part` in the message, no internal error. `timeout 20` guards
// against a hang (its status 124 fails the test).
void ExpectExit2(const CommandResult& r, const std::string& part, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\nstderr: " << r.err.substr(0, 2000);
  EXPECT_TRUE(Contains(r.err, part)) << what << "\nexpected: " << part << "\nstderr: " << r.err.substr(0, 2000);
  EXPECT_FALSE(Contains(r.err, "internal error")) << what;
}
CommandResult Magsim(const std::string& args, const TempDir& dir) { return RunMagsim(args, dir, "", "timeout 20"); }

std::string PaperText() { return magsim_test::ReadText(kPaperConfig); }

// "file:line:col" of the first `needle` in `text` as written to `path` (1-based, as yaml-cpp marks).
std::string PositionOf(const std::string& path, const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  const std::size_t line_start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
  const long line = std::count(text.begin(), text.begin() + static_cast<long>(at), '\n') + 1;
  return path + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

// A campaign of the paper maneuver, `extra` appended; the base is the shipped scenario.
std::string McText(const std::string& extra = "") {
  return "base: " + kPaperConfig + "\nruns: 2\nseed: 1\nset: [duration_s=60]\n" + extra;
}
std::string StudyText() { return magsim_test::ReadText(kStudyConfig); }

// The three configuration readers, each with `extra` appended to a valid file of its kind.
struct Reader {
  std::string name, text, command;  // command: "run X --check", "mc X --output D", "study X --output D"
};
std::vector<Reader> Readers(const TempDir& dir, const std::string& extra) {
  std::vector<Reader> readers;
  const std::string run = dir.Write("run.yaml", PaperText() + extra);
  readers.push_back({run, PaperText() + extra, "run " + ShellQuote(run) + " --check"});
  const std::string mc = dir.Write("mc.yaml", McText(extra));
  readers.push_back({mc, McText(extra), "mc " + ShellQuote(mc) + " --quiet --output " + ShellQuote(dir.File("mc_out"))});
  const std::string study = dir.Write("study.yaml", StudyText() + extra);
  readers.push_back({study, StudyText() + extra, "study " + ShellQuote(study) + " --output " + ShellQuote(dir.File("study_out"))});
  return readers;
}

// ---------------------------------------------------------------------------------------------
// Class 1: recursive aliases and alias expansion beyond the node budget.

TEST(YamlAliases, RecursiveAliasesAreRefusedAtTheAliasLineAndColumn) {
  const TempDir dir;
  for (const std::string doc : {"x: &a [1, *a]", "x: &a {k: *a}", "x: &a [[1, [2, *a]]]", "x: &a {k: [{j: *a}]}",
                                "x: &a\n  - 1\n  - *a", "? &a [*a]\n: 1"}) {
    for (const Reader& r : Readers(dir, "\n" + std::string(doc) + "\n")) {
      ExpectExit2(Magsim(r.command, dir), PositionOf(r.name, r.text, "*a") + ": recursive alias", r.command + "\n" + doc);
      EXPECT_FALSE(fs::exists(dir.File("mc_out")));
      EXPECT_FALSE(fs::exists(dir.File("study_out")));
    }
  }
  // A --set value obeys the same rule and names the flag.
  ExpectExit2(Magsim("run " + ShellQuote(kPaperConfig) + " --check --set " + ShellQuote("x=&a [1, *a]"), dir),
              "--set x=&a [1, *a]: recursive alias", "--set");
}

// Ten levels of ten aliases each: 10^10 nodes once expanded (the "billion laughs").
std::string Laughs(int levels, int width) {
  std::string t = "bomb:\n  a0: &a0 [x]\n";
  for (int level = 1; level <= levels; ++level) {
    t += "  a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < width; ++k) t += (k ? ", *a" : "*a") + std::to_string(level - 1);
    t += "]\n";
  }
  return t;
}

TEST(YamlAliases, ExpansionBeyondTheNodeBudgetIsRefusedAtOnce) {
  const TempDir dir;
  // 10 × 10 levels, 3 levels of 30 (27 000 nodes) and a flat list of 20 001 items: all beyond 20 000.
  std::string flat = "big: [1";
  for (int i = 0; i < 20000; ++i) flat += ",1";
  flat += "]\n";
  for (const std::string& doc : {Laughs(10, 10), Laughs(3, 30), Laughs(50, 2), flat}) {
    for (const Reader& r : Readers(dir, "\n" + doc)) {
      const auto start = std::chrono::steady_clock::now();
      const CommandResult result = Magsim(r.command, dir);
      ExpectExit2(result, "nodes (every alias counted as the whole node it repeats): the node budget", r.command);
      EXPECT_TRUE(Contains(result.err, r.name + ":")) << result.err;  // located in the file
      // A hang guard, not a speed claim (bench/yaml_bench.cpp measures): the old reader took minutes.
      EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
    }
  }
}

TEST(YamlAliases, TheBudgetCountsEveryAliasAsTheNodeItRepeats) {
  // A list of k scalars is 1 + k nodes: the budget admits exactly 20 000.
  const auto list = [](int items) {
    std::string t = "[1";
    for (int i = 1; i < items; ++i) t += ",1";
    return t + "]";
  };
  EXPECT_NO_THROW(ParseYamlDocument(list(19999), "a.yaml"));
  EXPECT_THROW(ParseYamlDocument(list(20000), "a.yaml"), InputError);
  // {a: &a [9 scalars], b: [N × *a]}: 1 map + key a + 10 + key b + 1 list + 10 N nodes.
  const auto aliased = [](int n) {
    std::string t = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\nb: [*a";
    for (int i = 1; i < n; ++i) t += ", *a";
    return t + "]\n";
  };
  EXPECT_NO_THROW(ParseYamlDocument(aliased(1998), "a.yaml"));  // 19 994 nodes
  try {
    ParseYamlDocument(aliased(1999), "a.yaml");  // 20 004 nodes
    FAIL();
  } catch (const InputError& e) {
    // 14 + 10 j > 20 000 first for the alias j = 1999, at column 5 + 4 (j − 1) of line 2.
    EXPECT_EQ(std::string(e.what()).rfind("a.yaml:2:7997: the document expands to more than 20000 nodes", 0), 0u)
        << e.what();
  }
  // Nesting: 64 levels are fine, 65 are not.
  EXPECT_NO_THROW(ParseYamlDocument(std::string(64, '[') + std::string(64, ']'), "a.yaml"));
  try {
    ParseYamlDocument(std::string(65, '[') + std::string(65, ']'), "a.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "a.yaml:1:65: lists and maps nested more than 64 levels deep")) << e.what();
  }
}

TEST(YamlAliases, AliasesWithinTheBudgetStillWork) {
  const TempDir dir;
  // Pitch and yaw share their gains through an anchor: the resolved scenario is the written-out one.
  std::string text = PaperText();
  const std::string pitch = "pitch: {P: 0.0015, D_s: 1100, N_rad_s: 1}", yaw = "yaw:   {P: 0.0015, D_s: 1100, N_rad_s: 1}";
  ASSERT_NE(text.find(pitch), std::string::npos);
  ASSERT_NE(text.find(yaw), std::string::npos);
  text.replace(text.find(pitch), pitch.size(), "pitch: &g {P: 0.0015, D_s: 1100, N_rad_s: 1}");
  text.replace(text.find(yaw), yaw.size(), "yaw: *g");
  fs::create_directories(dir.path() / "a");
  fs::create_directories(dir.path() / "b");
  const std::string aliased = dir.Write("a/cfg.yaml", text), written = dir.Write("b/cfg.yaml", PaperText());
  const CommandResult a = Magsim("run " + ShellQuote(aliased) + " --check", dir);
  const CommandResult b = Magsim("run " + ShellQuote(written) + " --check", dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  std::string a_out = a.out;
  for (std::size_t at; (at = a_out.find("/a/cfg.yaml")) != std::string::npos;) a_out.replace(at, 11, "/b/cfg.yaml");
  EXPECT_EQ(a_out, b.out);
  // An alias in a --set value refers to nothing in its own document: a YAML error naming the flag.
  ExpectExit2(Magsim("run " + ShellQuote(aliased) + " --check --set 'controller.roll=*g'", dir), "--set controller.roll=*g",
              "alias across documents");
}

// ---------------------------------------------------------------------------------------------
// Class 2: every input file is a regular file, read up to its cap.

TEST(RegularFilesOnly, FifosAndDevicesAreRefusedWithoutBlocking) {
  const TempDir dir;
  const std::string fifo = dir.File("pipe.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string fifo_tle = dir.File("pipe.tle");
  ASSERT_EQ(::mkfifo(fifo_tle.c_str(), 0600), 0);
  const std::string fifo_cof = dir.File("pipe.COF");
  ASSERT_EQ(::mkfifo(fifo_cof.c_str(), 0600), 0);
  const std::string csv = dir.Write("points.csv", "decimal_year,latitude_deg,longitude_deg,altitude_km\n2020.5,0,0,0\n");
  struct Case {
    std::string args, expected;
  };
  const auto orbit_file = [](const std::string& file) {
    return " --set " + ShellQuote("orbit={type: tle, tle_file: '" + file + "'}");
  };
  const std::string catalog_mc = dir.Write("cat_mc.yaml", McText("dispersions:\n  - {tle_catalog: {file: " + fifo_tle + "}}\n"));
  const std::string dev_mc = dir.Write("dev_mc.yaml", McText("dispersions:\n  - {tle_catalog: {file: /dev/zero}}\n"));
  const std::vector<Case> cases = {
      {"run " + fifo + " --check", fifo + ": is a FIFO (named pipe): the configuration must be a regular file"},
      {"mc " + fifo + " --output " + dir.File("o"), fifo + ": is a FIFO"},
      {"study " + fifo, fifo + ": is a FIFO"},
      {"orbit " + fifo, fifo + ": is a FIFO"},
      {"run /dev/zero --check", "/dev/zero: is a character device: the configuration must be a regular file"},
      {"run /dev/urandom --check", "/dev/urandom: is a character device"},
      {"run " + ShellQuote(kPaperConfig) + " --check" + orbit_file(fifo_tle), fifo_tle + ": is a FIFO (named pipe): the TLE file must be a regular file"},
      {"orbit " + ShellQuote(kPaperConfig) + orbit_file("/dev/zero"), "/dev/zero: is a character device: the TLE file"},
      {"run " + ShellQuote(kPaperConfig) + " --check" + orbit_file("/dev/urandom"), "/dev/urandom: is a character device"},
      {"mc " + catalog_mc + " --output " + dir.File("o"), fifo_tle + ": is a FIFO"},
      {"mc " + dev_mc + " --output " + dir.File("o"), "/dev/zero: is a character device"},
      {"field --model " + fifo_cof + " --input " + csv, "is not a regular file"},
      {"field --model IGRF14 --input " + fifo, fifo + ": is a FIFO (named pipe): the input CSV must be a regular file"},
      {"field --model IGRF14 --input /dev/zero", "/dev/zero: is a character device: the input CSV"},
      {"run " + ShellQuote(kPaperConfig) + " --check --set field.truth.model=" + fifo_cof, "is not a regular file"},
  };
  for (const Case& c : cases) ExpectExit2(Magsim(c.args, dir), c.expected, c.args);
  EXPECT_FALSE(fs::exists(dir.File("o")));
}

TEST(RegularFilesOnly, JournalsAndMergeInputsMustBeRegularFiles) {
  const TempDir dir;
  const std::string spec = dir.Write("mc.yaml", McText());
  const std::string out = dir.File("camp");
  ASSERT_EQ(Magsim("mc " + spec + " --quiet --output " + out, dir).exit_code, 0);
  // --resume onto a journal that is a FIFO, or a link to one: refused, the entry left as it is.
  fs::remove(fs::path(out) / "journal.txt");
  ASSERT_EQ(::mkfifo((fs::path(out) / "journal.txt").c_str(), 0600), 0);
  ExpectExit2(Magsim("mc " + spec + " --quiet --resume --output " + out, dir),
              "journal.txt: is a FIFO (named pipe), not a journal magsim wrote", "journal FIFO");
  EXPECT_TRUE(fs::is_fifo(fs::path(out) / "journal.txt"));
  // mc merge of a shard whose runs.csv or summary.json is a FIFO or a device.
  for (const std::string name : {"runs.csv", "summary.json"}) {
    const fs::path shard = dir.path() / ("shard_" + std::string(name));
    fs::create_directories(shard);
    fs::copy_file(fs::path(out) / "runs.csv", shard / "runs.csv");
    fs::copy_file(fs::path(out) / "summary.json", shard / "summary.json");
    fs::remove(shard / name);
    ASSERT_EQ(::mkfifo((shard / name).c_str(), 0600), 0);
    ExpectExit2(Magsim("mc merge " + shard.string() + " --output " + dir.File("merged"), dir), name + ": is a FIFO", name);
    fs::remove(shard / name);
    fs::create_symlink("/dev/zero", shard / name);
    ExpectExit2(Magsim("mc merge " + shard.string() + " --output " + dir.File("merged"), dir),
                name + ": is a character device", name);
  }
  EXPECT_FALSE(fs::exists(dir.File("merged")));
}

TEST(RegularFilesOnly, ReadingStopsAtTheCap) {
  const TempDir dir;
  // Exactly the cap is read; one byte more is refused, whatever stat says.
  const std::string at_cap = dir.Write("cap.txt", std::string(4096, 'x'));
  EXPECT_EQ(ReadInputFile(at_cap, 4096, "test file").size(), 4096u);
  try {
    ReadInputFile(dir.Write("over.txt", std::string(4097, 'x')), 4096, "test file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "over.txt: larger than 4 KiB, the most a test file may hold")) << e.what();
  }
  // A pipe that never ends: the read stops one byte past the cap.
  ::signal(SIGPIPE, SIG_IGN);  // the writer below meets a closed pipe
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::thread writer([&] {
    const std::string block(1 << 16, 'z');
    while (::write(fds[1], block.data(), block.size()) > 0) {
    }
  });
  EXPECT_THROW(ReadInputDescriptor(fds[0], 1 << 20, "<stdin>", "input CSV"), InputError);
  ::close(fds[0]);  // the writer's next write fails with EPIPE (ignored below) and it ends
  writer.join();
  // The CLI: a configuration one byte over 256 KiB, a sparse TLE file one byte over 64 MiB, and
  // /dev/zero on standard input.
  const std::string big = dir.Write("big.yaml", PaperText() + "# " + std::string(kMaxConfigFileBytes, 'p') + "\n");
  ExpectExit2(Magsim("run " + big + " --check", dir), "big.yaml: larger than 256 KiB, the most a configuration may hold",
              "config cap");
  const std::string sparse = dir.File("sparse.tle");
  { std::ofstream(sparse).close(); }
  fs::resize_file(sparse, kMaxInputFileBytes + 1);
  ExpectExit2(Magsim("orbit " + ShellQuote(kPaperConfig) + " --set " + ShellQuote("orbit={type: tle, tle_file: '" + sparse + "'}"), dir),
              "sparse.tle: larger than 64 MiB, the most a TLE file may hold", "TLE cap");
  ExpectExit2(RunMagsim("field --model IGRF14", dir, "/dev/zero", "timeout 20"), "<stdin>: more than 64 MiB", "stdin cap");
}

// ---------------------------------------------------------------------------------------------
// Class 3: SIGINT / SIGTERM within a second in every phase, nothing left behind.

// `magsim <args>` started through the shell (which execs it, so the pid is magsim's).
pid_t Spawn(const std::string& args, const std::string& stdin_path = "/dev/null") {
  const std::string command = "exec " + ShellQuote(magsim_test::MagsimBinary()) + " " + args + " <" +
                              ShellQuote(stdin_path) + " >/dev/null 2>/dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Sends `sig` after `after_s`, then waits at most `limit_s`: {the shell's status (128 + a signal that
// killed it), the seconds from the signal to the exit}. A process still alive then is killed.
std::pair<int, double> SignalAndWait(pid_t pid, int sig, double after_s, double limit_s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(after_s));
  const auto sent = std::chrono::steady_clock::now();
  ::kill(pid, sig);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    if (done == pid) return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), waited};
    if (waited > limit_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return {-1, waited};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

// No magsim temporary (`*.tmp.<pid>`) anywhere under `dir`.
void ExpectNoTemporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_FALSE(Contains(e.path().filename().string(), ".tmp.")) << e.path();
  }
}

TEST(SignalsInEveryPhase, SetUpOfALargeCatalogueEndsWithinASecond) {
  const TempDir dir;
  const std::string catalog = dir.Write("catalog.tle", magsim_test::SyntheticTleCatalog(100000));
  const std::string spec = dir.Write(
      "mc.yaml", "base: " + kPaperConfig + "\nruns: 100000\nseed: 1\nset:\n  - epoch=2006-06-27T00:00:00Z\n" +
                     "  - \"orbit={type: tle, tle_file: '" + catalog + "', tle_name: SAT 000000}\"\n" +
                     "dispersions:\n  - {name: satellite, tle_catalog: {file: catalog.tle, grid: true}}\n");
  for (const int sig : {SIGINT, SIGTERM}) {
    const pid_t pid = Spawn("mc " + spec + " --quiet --output " + dir.File("out"));
    const auto [status, waited] = SignalAndWait(pid, sig, 0.3, 5.0);
    EXPECT_EQ(status, 128 + sig);
    EXPECT_LT(waited, 1.0);
    EXPECT_FALSE(fs::exists(dir.File("out"))) << "set-up interrupted, yet an output was left";
  }
}

TEST(SignalsInEveryPhase, WaitingForInputEndsWithinASecond) {
  const TempDir dir;
  // Standard input is a FIFO whose writer (this test) never writes: `field` waits in read(2).
  const std::string fifo = dir.File("stdin.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int keep_open = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);  // a writer that stays
  for (const int sig : {SIGINT, SIGTERM}) {
    const pid_t pid = Spawn("field --model IGRF14 --output " + dir.File("field.csv"), fifo);
    const auto [status, waited] = SignalAndWait(pid, sig, 0.5, 5.0);
    EXPECT_EQ(status, 128 + sig);
    EXPECT_LT(waited, 1.0);
  }
  ::close(keep_open);
  EXPECT_FALSE(fs::exists(dir.File("field.csv")));
  ExpectNoTemporaries(dir.path());
}

TEST(SignalsInEveryPhase, RunsStopWithinASecondAndKeepNothing) {
  const TempDir dir;
  // run: 1e7 s takes ~20 s; a campaign of two such runs.
  const pid_t run = Spawn("run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=1e7 --output " + dir.File("run"));
  const auto [run_status, run_waited] = SignalAndWait(run, SIGTERM, 1.0, 5.0);
  EXPECT_EQ(run_status, 143);
  EXPECT_LT(run_waited, 1.0);
  EXPECT_FALSE(fs::exists(dir.File("run")));
  const std::string spec = dir.Write("mc.yaml", "base: " + kPaperConfig + "\nruns: 2\nseed: 1\nset: [duration_s=1e7]\n");
  const pid_t mc = Spawn("mc " + spec + " --quiet --threads 2 --output " + dir.File("camp"));
  const auto [mc_status, mc_waited] = SignalAndWait(mc, SIGINT, 1.0, 5.0);
  EXPECT_EQ(mc_status, 130);
  EXPECT_LT(mc_waited, 1.0);
  // The journal holds its two header lines and no run: both were stopped, neither is a row.
  EXPECT_EQ(magsim_test::NonEmptyLines(magsim_test::ReadText(dir.File("camp") + "/journal.txt")).size(), 2u);
  EXPECT_FALSE(fs::exists(dir.File("camp") + "/runs.csv"));
  ExpectNoTemporaries(dir.path());
}

TEST(SignalsInEveryPhase, WritingIntoAStalledFifoEndsWithinASecond) {
  const TempDir dir;
  // The reader opens the FIFO and never reads: 12 001 rows (3 MB) fill the pipe and the write blocks.
  const std::string fifo = dir.File("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  for (const int sig : {SIGINT, SIGTERM}) {
    const pid_t pid = Spawn("orbit " + ShellQuote(kPaperConfig) + " --interval-s 1 --output " + fifo);
    const auto [status, waited] = SignalAndWait(pid, sig, 1.5, 5.0);
    EXPECT_EQ(status, 128 + sig);
    EXPECT_LT(waited, 1.0);
  }
  ::close(reader);
  EXPECT_TRUE(fs::is_fifo(fifo));  // written into, never replaced
  ExpectNoTemporaries(dir.path());
}

// ---------------------------------------------------------------------------------------------
// Class 4: what an output path may be.

struct Stat {
  bool ok{false};
  struct stat st {};
};
Stat Lstat(const std::string& path) {
  Stat s;
  s.ok = ::lstat(path.c_str(), &s.st) == 0;
  return s;
}

std::string OrbitArgs(const std::string& output) {
  return "orbit " + ShellQuote(kPaperConfig) + " --set duration_s=600 --interval-s 60 --output " + ShellQuote(output);
}

// A 60 s run of the paper maneuver into the directory `out`.
std::string ShortRunArgs(const std::string& out) {
  return "run " + ShellQuote(kPaperConfig) + " --quiet --set duration_s=60 --output " + ShellQuote(out);
}

// A UNIX socket bound at `path` (close the descriptor returned when done).
int BindSocket(const std::string& path) {
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  EXPECT_EQ(::bind(sock, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0) << path;
  return sock;
}

TEST(OutputPaths, DevicesFifosAndFdLinksAreWrittenDirectly) {
  const TempDir dir;
  // The bytes a regular file gets are the truth for every other kind of output.
  ASSERT_EQ(Magsim(OrbitArgs(dir.File("regular.csv")), dir).exit_code, 0);
  const std::string expected = magsim_test::ReadText(dir.File("regular.csv"));
  ASSERT_GT(expected.size(), 100u);
  // /dev/null stays the device it was (same device number, still a character device).
  const Stat null_before = Lstat("/dev/null");
  const CommandResult to_null = Magsim(OrbitArgs("/dev/null"), dir);
  EXPECT_EQ(to_null.exit_code, 0) << to_null.err;
  const Stat null_after = Lstat("/dev/null");
  EXPECT_TRUE(S_ISCHR(null_after.st.st_mode));
  EXPECT_EQ(null_after.st.st_rdev, null_before.st.st_rdev);
  EXPECT_EQ(null_after.st.st_ino, null_before.st.st_ino);
  const std::string csv = dir.Write("points.csv", "decimal_year,latitude_deg,longitude_deg,altitude_km\n2020.5,0,0,0\n");
  EXPECT_EQ(Magsim("field --model IGRF14 --input " + csv + " --output /dev/null", dir).exit_code, 0);
  // /proc/self/fd/1: the command's standard output (a file of RunMagsim's here).
  const CommandResult to_fd = Magsim(OrbitArgs("/proc/self/fd/1"), dir);
  EXPECT_EQ(to_fd.exit_code, 0) << to_fd.err;
  EXPECT_EQ(to_fd.out, expected);
  // A FIFO with a reader gets the whole output; the FIFO stays a FIFO.
  const std::string fifo = dir.File("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // a reader before magsim opens it
  ASSERT_GE(reader, 0);
  std::atomic<bool> finished{false};
  std::thread drain([&] {
    char buffer[4096];
    for (;;) {
      const bool last = finished;  // read once more after the command ended
      const ssize_t n = ::read(reader, buffer, sizeof buffer);
      if (n > 0) {
        received.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      if (last) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // no writer yet, or no data yet
    }
  });
  const CommandResult to_fifo = Magsim(OrbitArgs(fifo), dir);
  finished = true;
  drain.join();
  ::close(reader);
  EXPECT_EQ(to_fifo.exit_code, 0) << to_fifo.err;
  EXPECT_EQ(received, expected);
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A FIFO nobody reads is refused at once (never waited on) and left as it is.
  ExpectExit2(Magsim(OrbitArgs(fifo), dir), "out.fifo: is a FIFO that no process reads", "FIFO without a reader");
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A character device node of our own (root only: mknod), e.g. a second /dev/null.
  if (::geteuid() == 0) {
    const std::string node = dir.File("null.dev");
    ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
    EXPECT_EQ(Magsim(OrbitArgs(node), dir).exit_code, 0);
    EXPECT_TRUE(S_ISCHR(Lstat(node).st.st_mode));
  }
}

TEST(OutputPaths, WhatCannotBeWrittenIsRefusedAndLeftAsItIs) {
  const TempDir dir;
  const std::string directory = dir.File("a_dir");
  fs::create_directory(directory);
  const std::string dangling = dir.File("dangling.csv");
  fs::create_symlink(dir.File("nowhere/at/all"), dangling);
  const std::string socket_path = dir.File("sock");
  const int sock = BindSocket(socket_path);
  std::vector<std::pair<std::string, std::string>> cases = {
      {directory, "a_dir: is a directory: an output file may replace only a regular file"},
      {dangling, "dangling.csv: is a symbolic link to nothing"},
      {socket_path, "sock: is a socket"},
  };
  if (::geteuid() == 0) {
    const std::string block = dir.File("block.dev");
    ASSERT_EQ(::mknod(block.c_str(), S_IFBLK | 0600, makedev(7, 0)), 0);
    cases.push_back({block, "block.dev: is a block device"});
  }
  const std::string csv = dir.Write("points.csv", "decimal_year,latitude_deg,longitude_deg,altitude_km\n2020.5,0,0,0\n");
  for (const auto& [path, expected] : cases) {
    const Stat before = Lstat(path);
    ExpectExit2(Magsim(OrbitArgs(path), dir), expected, path);
    ExpectExit2(Magsim("field --model IGRF14 --input " + csv + " --output " + ShellQuote(path), dir), expected, path);
    const Stat after = Lstat(path);
    EXPECT_EQ(after.st.st_ino, before.st.st_ino) << path;
    EXPECT_EQ(after.st.st_mode, before.st.st_mode) << path;
  }
  EXPECT_FALSE(fs::exists(dir.File("nowhere")));
  ::close(sock);
  ExpectNoTemporaries(dir.path());
}

TEST(OutputPaths, ALinkToARegularFileReplacesThatFileAndKeepsTheLink) {
  const TempDir dir;
  fs::create_directory(dir.path() / "real");
  magsim_test::WriteText(dir.File("real/orbit.csv"), "old\n");
  fs::create_symlink("real/orbit.csv", dir.path() / "link.csv");
  ASSERT_EQ(Magsim(OrbitArgs(dir.File("plain.csv")), dir).exit_code, 0);
  ASSERT_EQ(Magsim(OrbitArgs(dir.File("link.csv")), dir).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir.path() / "link.csv"), "real/orbit.csv");
  EXPECT_EQ(magsim_test::ReadText(dir.File("real/orbit.csv")), magsim_test::ReadText(dir.File("plain.csv")));
  ExpectNoTemporaries(dir.path());
}

TEST(OutputPaths, AnOutputDirectoryKeepsTheUsersLinksAndSpecialFiles) {
  const TempDir dir;
  const std::string out = dir.File("out"), run = ShortRunArgs(out);
  ASSERT_EQ(Magsim(run, dir).exit_code, 0);
  // Elsewhere, a directory with content the link points to; in the output: the link, a dangling
  // link, a FIFO, a socket, and a sub-directory holding a link to /etc and a FIFO.
  fs::create_directories(dir.path() / "elsewhere" / "deep");
  magsim_test::WriteText(dir.File("elsewhere/deep/data.txt"), "mine\n");
  fs::create_symlink("../elsewhere", fs::path(out) / "to_dir");
  fs::create_symlink("missing_target", fs::path(out) / "dangling");
  ASSERT_EQ(::mkfifo((fs::path(out) / "fifo").c_str(), 0600), 0);
  fs::create_directory(fs::path(out) / "notes");
  fs::create_symlink("/etc", fs::path(out) / "notes" / "etc");
  ASSERT_EQ(::mkfifo((fs::path(out) / "notes" / "pipe").c_str(), 0600), 0);
  const int sock = BindSocket((fs::path(out) / "sock").string());
  const std::vector<std::string> kept = {"to_dir", "dangling", "fifo", "sock", "notes/etc", "notes/pipe"};
  std::vector<Stat> before;
  for (const std::string& name : kept) before.push_back(Lstat(out + "/" + name));
  for (int round = 0; round < 2; ++round) {  // every later run keeps them too
    const CommandResult r = Magsim(run, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const Stat now = Lstat(out + "/" + kept[i]);
      ASSERT_TRUE(now.ok) << kept[i];
      EXPECT_EQ(now.st.st_mode, before[i].st.st_mode) << kept[i];
      EXPECT_EQ(now.st.st_ino, before[i].st.st_ino) << kept[i] << ": the same entry (hard link), not a copy";
    }
  }
  EXPECT_EQ(fs::read_symlink(fs::path(out) / "to_dir"), "../elsewhere");
  EXPECT_EQ(fs::read_symlink(fs::path(out) / "dangling"), "missing_target");
  EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
  // The linked directory was neither copied nor touched.
  EXPECT_EQ(magsim_test::ReadText(dir.File("elsewhere/deep/data.txt")), "mine\n");
  ::close(sock);
  ExpectNoTemporaries(dir.path());
}

TEST(OutputPaths, AnEntryTheRunWouldReplaceIsRefusedOnceNamingIt) {
  const TempDir dir;
  const std::string out = dir.File("out"), run = ShortRunArgs(out);
  ASSERT_EQ(Magsim(run, dir).exit_code, 0);
  const fs::path log = fs::path(out) / "igrf.csv";
  const auto make = [&](int kind) {
    fs::remove_all(log);
    if (kind == 0) {
      ASSERT_EQ(::mkfifo(log.c_str(), 0600), 0);
    }
    if (kind == 1) fs::create_symlink("/etc/passwd", log);
    if (kind == 2) fs::create_directory(log);
  };
  const char* what[] = {"a FIFO (named pipe)", "a symbolic link", "a directory"};
  for (int kind = 0; kind < 3; ++kind) {
    make(kind);
    const Stat before = Lstat(log.string());
    ExpectExit2(Magsim(run, dir), "igrf.csv: is " + std::string(what[kind]) + ", not a file of an earlier run", what[kind]);
    EXPECT_EQ(Lstat(log.string()).st.st_ino, before.st.st_ino);
  }
  ExpectNoTemporaries(dir.path());
}

// ---------------------------------------------------------------------------------------------
// Class 5: an SGP4 orbit that leaves the shell stops the command, naming the satellite and time.

// The runaway twin of CBERS 2 (tests/orbits/orbit_shell_test.cpp: below 100 km at 113 400 s).
std::pair<std::string, std::string> RunawayLines() {
  const std::string entry = magsim_test::SyntheticTleEntry(0, " 91600+1");
  const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
  return {entry.substr(l1, 69), entry.substr(l2, 69)};
}

TEST(UnphysicalTle, RunAndOrbitStopWithTheSatelliteAndTheTime) {
  const TempDir dir;
  const auto [l1, l2] = RunawayLines();
  // Its epoch is 2006-06-26T18:52:04; 2006-06-27T00:00 is 18 476 s later.
  const std::string inline_set = " --set epoch=2006-06-27T00:00:00Z --set duration_s=100000 --set " +
                                 ShellQuote("orbit={type: tle, tle: ['" + l1 + "', '" + l2 + "']}");
  const std::string tle_file = dir.Write("runaway.tle", "\n\nRUNAWAY 1\n" + l1 + "\n" + l2 + "\n");
  const std::string file_set = " --set epoch=2006-06-27T00:00:00Z --set duration_s=100000 --set " +
                               ShellQuote("orbit={type: tle, tle_file: '" + tle_file + "', tle_name: RUNAWAY 1}");
  for (const std::string command : {"orbit", "run"}) {
    const std::string out = dir.File("out");
    const CommandResult a = Magsim(std::string(command) + " " + ShellQuote(kPaperConfig) + inline_set + " --output " + out, dir);
    ExpectExit2(a, "orbit.tle (catalog number 1): at t = 94920 s into the run", command);
    EXPECT_TRUE(Contains(a.err, "below the 100 km floor of the orbit shell (the satellite decays)")) << a.err;
    const CommandResult b = Magsim(std::string(command) + " " + ShellQuote(kPaperConfig) + file_set + " --output " + out, dir);
    ExpectExit2(b, "runaway.tle:4 (\"RUNAWAY 1\", catalog number 1): at t = 94920 s into the run (2006-06-28T02:22:00", command);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(UnphysicalTle, ACampaignRecordsTheFailureAsThatRunsRow) {
  const TempDir dir;
  const auto [l1, l2] = RunawayLines();
  const std::string good = magsim_test::SyntheticTleEntry(1) + magsim_test::SyntheticTleEntry(2);
  const std::string catalog = dir.Write("mixed.tle", good + "RUNAWAY\n" + l1 + "\n" + l2 + "\n");
  const std::string spec = dir.Write(
      "mc.yaml", "base: " + kPaperConfig + "\nruns: 3\nseed: 1\nset:\n  - epoch=2006-06-28T12:00:00Z\n" +
                     "  - duration_s=120\n  - \"orbit={type: tle, tle_file: '" + catalog + "', tle_name: SAT 000001}\"\n" +
                     "dispersions:\n  - {name: satellite, tle_catalog: {file: mixed.tle, grid: true}}\n");
  const CommandResult r = Magsim("mc " + spec + " --quiet --output " + dir.File("camp"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = magsim_test::NonEmptyLines(magsim_test::ReadText(dir.File("camp/runs.csv")));
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> header = mc::SplitCsvLine(rows[0]);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = mc::SplitCsvLine(rows[i]);
    if (f[column("satellite")] == "RUNAWAY") {
      EXPECT_EQ(f[column("status")], "error");
      EXPECT_TRUE(Contains(f[column("message")], "mixed.tle:8 (\"RUNAWAY\", catalog number 1): at t = 0 s into the run"))
          << f[column("message")];
    } else {
      EXPECT_EQ(f[column("status")], "ok") << rows[i];
    }
  }
}

TEST(UnphysicalTle, DeepSpaceSetsAreRefusedNamingSdp4) {
  const TempDir dir;
  std::string entry = magsim_test::SyntheticTleEntry(5);
  const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
  const std::string line1 = entry.substr(l1, 69);
  std::string line2 = entry.substr(l2, 69);
  line2.replace(52, 11, " 2.00000000");
  line2 = magsim_test::WithChecksum(line2);
  const std::string set = " --set epoch=2006-06-27T00:00:00Z --set " + ShellQuote("orbit={type: tle, tle: ['" + line1 + "', '" + line2 + "']}");
  for (const std::string command : {"orbit", "run"}) {
    ExpectExit2(Magsim(command + " " + ShellQuote(kPaperConfig) + set, dir), "needs SDP4, which magsim does not implement", command);
  }
  const std::string catalog = dir.Write("deep.tle", magsim_test::SyntheticTleEntry(1) + "DEEP\n" + line1 + "\n" + line2 + "\n");
  const std::string spec = dir.Write("mc.yaml", McText("dispersions:\n  - {tle_catalog: {file: deep.tle}}\n"));
  ExpectExit2(Magsim("mc " + spec + " --output " + dir.File("camp"), dir), "deep.tle:5 \"DEEP\": period 719.9", "mc");
  EXPECT_FALSE(fs::exists(dir.File("camp")));
}

// ---------------------------------------------------------------------------------------------
// Class 6: a tle_catalog campaign reads its catalogue once and plans every run from it.

TEST(TleCatalogSetup, EveryEntryOfALargeGridIsPlannedAndFlown) {
  const TempDir dir;
  const int entries = 3000;
  const std::string catalog = dir.Write("catalog.tle", magsim_test::SyntheticTleCatalog(entries));
  const std::string spec_path = dir.Write(
      "mc.yaml", "base: " + kPaperConfig + "\nruns: 3000\nseed: 1\nset:\n  - epoch=2006-06-27T00:00:00Z\n" +
                     "  - duration_s=30\n  - \"orbit={type: tle, tle_file: '" + catalog + "', tle_name: SAT 000000}\"\n" +
                     "dispersions:\n  - {name: satellite, tle_catalog: {file: catalog.tle, grid: true}}\n");
  const mc::CampaignSpec spec = mc::LoadCampaignSpec(spec_path);
  ASSERT_EQ(spec.dispersions.size(), 1u);
  EXPECT_EQ(spec.dispersions[0].values.size(), 3000u);
  EXPECT_EQ(spec.GridCells(), 3000);
  // A single grid's digit is the run index: run k flies entry k, named as the generator names it.
  for (const long long k : {0LL, 1234LL, 2999LL}) {
    char name[16];
    std::snprintf(name, sizeof name, "SAT %06lld", k);
    EXPECT_EQ(mc::DrawRun(spec, k).values[0], name);
    const std::vector<std::string> row = mc::SplitCsvLine(mc::ExecuteRun(spec, k, ""));
    EXPECT_EQ(row[2], name);
    EXPECT_NEAR(std::stod(row[3]), 98.4283, 1e-9) << "the inclination of the generated element sets";
    EXPECT_EQ(row[row.size() - 2], "ok") << row.back();
  }
}

TEST(TleCatalogSetup, TheCatalogueIsParsedOnceWhileTheFileIsUnchanged) {
  const TempDir dir;
  const std::string path = dir.Write("c.tle", magsim_test::SyntheticTleCatalog(3));
  const auto first = ReadTleCatalog(path);
  EXPECT_EQ(ReadTleCatalog(path).get(), first.get());
  EXPECT_EQ(FindTle(*first, "SAT 000002", "tle_name").line_number, 8);  // its line 1 follows the name on line 7
  EXPECT_THROW(FindTle(*first, "SAT 000003", "tle_name"), InputError);
  // Rewritten with a later modification time: read again, with the new entries.
  magsim_test::WriteText(path, magsim_test::SyntheticTleCatalog(5));
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(2));
  const auto second = ReadTleCatalog(path);
  EXPECT_NE(second.get(), first.get());
  EXPECT_EQ(second->entries.size(), 5u);
  EXPECT_EQ(FindTle(*second, "SAT 000004", "tle_name").name, "SAT 000004");
  // A repeated name is found as "more than one".
  const std::string twice = dir.Write("twice.tle", magsim_test::SyntheticTleEntry(1) + magsim_test::SyntheticTleEntry(1));
  try {
    FindTle(*ReadTleCatalog(twice), "SAT 000001", "tle_name");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "the TLE file holds 2 entries of that name")) << e.what();
  }
  const std::string spec = dir.Write("mc.yaml", McText("dispersions:\n  - {tle_catalog: {file: twice.tle}}\n"));
  ExpectExit2(Magsim("mc " + spec + " --output " + dir.File("camp"), dir),
              "entry " + twice + ":5 \"SAT 000001\": tle_catalog needs unique, non-empty names", "duplicate name");
}

// ---------------------------------------------------------------------------------------------
// Class 7: a value quoted in a message is at most 80 bytes.

// The longest run of `c` in `s`.
std::size_t LongestRun(const std::string& s, char c) {
  std::size_t best = 0, run = 0;
  for (char x : s) {
    run = x == c ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

TEST(Messages, LongUserValuesAreClippedEverywhere) {
  const TempDir dir;
  const std::string huge(200000, 'Q');  // under the 256 KiB cap
  const std::string tle = std::string(MAGSIM_SOURCE_DIR) + "/configs/leo_sample.tle";
  std::string tle_config = PaperText();
  tle_config.replace(tle_config.find("orbit:"), 6, "old_orbit:");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"tle_name.yaml", tle_config + "\norbit: {type: tle, tle_file: '" + tle + "', tle_name: " + huge + "}\n"},
      {"key.yaml", PaperText() + "\n" + huge + ": 1\n"},
      {"value.yaml", PaperText() + "\nloops_extra: [" + huge + "]\n"},
      {"mc_name.yaml", McText("dispersions:\n  - {key: orbit.raan_deg, name: \"" + huge + ",\", uniform: {min: 0, max: 1}}\n")},
      {"mc_key.yaml", McText("dispersions:\n  - {key: " + huge + ", uniform: {min: 0, max: 1}}\n")},
      {"mc_value.yaml", McText("dispersions:\n  - {key: allocation.method, choice: [" + huge + "]}\n")},
      {"mode.yaml", PaperText() + "\nmodes:\n  - {name: " + huge + ", law: pd, max_duration_s: 0.3}\n  - {name: b, law: pd}\n"},
  };
  for (const auto& [name, text] : files) {
    const std::string path = dir.Write(name, text);
    const std::string command = name.rfind("mc_", 0) == 0 ? "mc " + path + " --output " + dir.File("o") : "run " + path + " --check";
    const CommandResult r = Magsim(command, dir);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err.substr(0, 500);
    EXPECT_LE(LongestRun(r.err, 'Q'), kMaxQuotedValueBytes) << name << ": " << r.err.substr(0, 500);
    EXPECT_LT(r.err.size(), 2000u) << name;
  }
  // Long paths, flags and values on the command line (each under Linux's 128 KiB argument limit).
  const std::string long_path = "/" + std::string(3000, 'Q') + "/x.yaml";
  const std::vector<std::string> commands = {
      "run " + long_path,
      "run " + ShellQuote(kPaperConfig) + " --check --set " + std::string(100000, 'Q') + "=1",
      "run " + ShellQuote(kPaperConfig) + " --check --set orbit.altitude_km=" + std::string(100000, 'Q'),
      "run " + ShellQuote(kPaperConfig) + " --check --set " + ShellQuote("orbit={type: tle, tle_file: '" + tle + "', tle_name: " + std::string(100000, 'Q') + "}"),
      "orbit " + ShellQuote(kPaperConfig) + " --output /" + std::string(4000, 'Q') + "/o.csv",
      "field --model " + std::string(100000, 'Q') + " --input " + dir.Write("p.csv", "decimal_year,latitude_deg,longitude_deg,altitude_km\n"),
      "field --model IGRF14 --input /" + std::string(4000, 'Q'),
  };
  for (const std::string& c : commands) {
    const CommandResult r = Magsim(c, dir);
    EXPECT_EQ(r.exit_code, 2) << c.substr(0, 100) << ": " << r.err.substr(0, 500);
    EXPECT_LE(LongestRun(r.err, 'Q'), kMaxQuotedValueBytes) << c.substr(0, 100) << ": " << r.err.substr(0, 500);
  }
}

// ---------------------------------------------------------------------------------------------
// Class 8: one document, standard tags only, a YAML type that fits the key; help agrees.

TEST(StrictYaml, ASecondDocumentIsRefusedEvenAMalformedOne) {
  const TempDir dir;
  for (const std::string tail : {"---\nx: 1\n", "---\n", "...\n--- [unclosed\n", "--- !foo\n", "...\nfoo: [\n"}) {
    for (const Reader& r : Readers(dir, "\n" + tail)) {
      const CommandResult result = Magsim(r.command, dir);
      ExpectExit2(result, "second YAML document", r.command + "\n" + tail);
      EXPECT_TRUE(Contains(result.err, r.name + ":")) << result.err;
    }
  }
  ExpectExit2(Magsim("run " + ShellQuote(kPaperConfig) + " --check --set " + ShellQuote("duration_s=600\n---\n7"), dir),
              "--set duration_s=600", "--set with two documents");
  // A document end marker alone ends the one document: accepted.
  const std::string ended = dir.Write("ended.yaml", PaperText() + "\n...\n");
  EXPECT_EQ(Magsim("run " + ShellQuote(ended) + " --check", dir).exit_code, 0);
}

TEST(StrictYaml, TagsOtherThanTheStandardOnesAreRefused) {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"duration_s=!!str 12000", "duration_s = !!str 12000: must be a number (the tag !!str makes it another type)"},
      {"duration_s=\"12000\"", "duration_s = 12000: must be a number (a quoted value is text)"},
      {"duration_s='12000'", "must be a number (a quoted value is text)"},
      {"duration_s=!foo 12000", "tag !foo on a scalar: magsim reads untagged values or the standard tag"},
      {"orbit.sun_synchronous=!!str true", "must be true or false (the tag !!str makes it another type)"},
      {"orbit.sun_synchronous=\"true\"", "must be true or false (a quoted value is text)"},
      {"seed=!!str 5", "must be a whole number in [0, 18446744073709551615] (the tag !!str makes it another type)"},
      {"spacecraft.inertia_kgm2=[30, !!str 40, 20]", "(the tag !!str makes it another type)"},
      {"allocation.method=!!int 5", "allocation.method = !!int 5: must be a string (the tag !!int makes it another type)"},
      {"orbit=!!seq {altitude_km: 500}", "tag !!seq on a map"},
      {"orbit=!mystuff {altitude_km: 500}", "tag !mystuff on a map"},
      {"x=!!binary aGVsbG8=", "tag !!binary on a scalar"},
      {"x=!<tag:example.com,2000:thing> 1", "tag tag:example.com,2000:thing on a scalar"},
      {"x=!!set {a: 1}", "tag !!set on a map"},
  };
  for (const auto& [set, expected] : cases) {
    ExpectExit2(Magsim("run " + ShellQuote(kPaperConfig) + " --check --set " + ShellQuote(set), dir), expected, set);
  }
  // In a file, with a %TAG directive defining a handle.
  const std::string tagged = dir.Write("tagged.yaml", "%TAG !e! tag:example.com,2000:\n---\n" + PaperText() + "\nx: !e!thing 1\n");
  ExpectExit2(Magsim("run " + ShellQuote(tagged) + " --check", dir), "tag tag:example.com,2000:thing on a scalar", "%TAG");
  // The mc and study readers apply the same rules.
  const std::string mc = dir.Write("mc.yaml", McText("dispersions:\n  - {key: orbit.raan_deg, uniform: {min: !!str 0, max: 1}}\n"));
  ExpectExit2(Magsim("mc " + mc + " --output " + dir.File("o"), dir), "min = !!str 0: must be a number (the tag !!str", "mc");
  const std::string mc_seed = dir.Write("mc_seed.yaml", "base: " + kPaperConfig + "\nruns: 2\nseed: \"7\"\n");
  ExpectExit2(Magsim("mc " + mc_seed + " --output " + dir.File("o"), dir), "seed = 7: must be a whole number", "mc seed");
  const std::string mc_choice = dir.Write("mc_choice.yaml", McText("dispersions:\n  - {key: orbit.raan_deg, choice: [\"60\", 120]}\n"));
  ExpectExit2(Magsim("mc " + mc_choice + " --output " + dir.File("o"), dir), "must be a number (a quoted value is text)",
              "a quoted choice stays text for the scenario");
  const std::string sensor = std::string(MAGSIM_SOURCE_DIR) + "/configs/studies/sensor_sweep.yaml";
  ExpectExit2(Magsim("study " + ShellQuote(sensor) + " --output " + dir.File("o") + " --set " + ShellQuote("noise_nT=[0, \"10\"]"), dir),
              "must be a list of numbers, e.g. [0, 10, 30] (a quoted value is text)", "study list");
  EXPECT_FALSE(fs::exists(dir.File("o")));
}

TEST(StrictYaml, StandardTagsThatFitTheKeyAreAccepted) {
  const TempDir dir;
  const std::string untagged = Magsim("run " + ShellQuote(kPaperConfig) + " --check", dir).out;
  ASSERT_FALSE(untagged.empty());
  const std::string tagged = Magsim("run " + ShellQuote(kPaperConfig) + " --check --set 'duration_s=!!float 12000'" +
                                        " --set 'step_s=!!float 0.5' --set 'orbit.sun_synchronous=!!bool true'" +
                                        " --set 'seed=!!int 0' --set 'allocation.method=!!str eq24'",
                                    dir).out;
  EXPECT_EQ(tagged, untagged);  // the same resolved scenario as without the tags
}

TEST(StrictYaml, FlagsAgreeWithTheirHelp) {
  const TempDir dir;
  const CommandResult help = Magsim("orbit --help", dir);
  ASSERT_TRUE(Contains(help.out, "in (0, duration_s]")) << help.out;
  for (const std::string v : {"0", "-60", "12001", "nan", "inf"}) {
    ExpectExit2(Magsim("orbit " + ShellQuote(kPaperConfig) + " --interval-s " + v, dir), "--interval-s", v);
  }
  EXPECT_EQ(Magsim("orbit " + ShellQuote(kPaperConfig) + " --set duration_s=60", dir).exit_code, 0);  // the default
  EXPECT_EQ(Magsim("orbit " + ShellQuote(kPaperConfig) + " --interval-s 12000", dir).exit_code, 0);   // the bound
  const std::string csv = dir.Write("points.csv", "decimal_year,latitude_deg,longitude_deg,altitude_km\n2020.5,0,0,0\n");
  EXPECT_EQ(Magsim("field --model IGRF14 --input " + csv, dir).exit_code, 0);
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--degree 0", "--degree 0: must be ≥ 1"}, {"--degree -1", "--degree -1: must be ≥ 1"}, {"--kind ''", "--kind"}}) {
    ExpectExit2(Magsim("field --model IGRF14 --input " + csv + " " + args, dir), expected, args);
  }
}

}  // namespace
}  // namespace magsim
