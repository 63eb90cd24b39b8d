// Model catalog: finding coefficient files by name (model_catalog.hpp, data/README.md).
//
// Truth source: the documented search order — explicit --data-dir, then $MAGSIM_DATA_DIR, then the
// installed data directory <dir of the executable>/../share/magsim/data, then <repo>/data; in each
// directory igrf/NAME.SHC, wmm/NAME.COF, NAME.SHC, NAME.COF, names compared case-insensitively —
// and the location of the files the repository ships.
// Every test that sets MAGSIM_DATA_DIR restores it (EnvGuard), so the order of tests does not matter.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::DataFile;

// Sets (or unsets) MAGSIM_DATA_DIR for the scope of a test, restoring the previous value.
class EnvGuard {
 public:
  explicit EnvGuard(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("MAGSIM_DATA_DIR")) old_ = old;
    if (value) {
      ::setenv("MAGSIM_DATA_DIR", value->c_str(), 1);
    } else {
      ::unsetenv("MAGSIM_DATA_DIR");
    }
  }
  ~EnvGuard() {
    if (old_) {
      ::setenv("MAGSIM_DATA_DIR", old_->c_str(), 1);
    } else {
      ::unsetenv("MAGSIM_DATA_DIR");
    }
  }

 private:
  std::optional<std::string> old_;
};

// A minimal valid degree-1 SHC file (its content identifies it).
std::string TinyShc(double g10) {
  return "# test model\n1 1 2 2 1 2000.0 2005.0\n2000.0 2005.0\n1 0 " + std::to_string(g10) + " " +
         std::to_string(g10) + "\n1 1 0 0\n1 1 0 0\n";
}

bool SameFile(const std::string& a, const std::string& b) { return fs::equivalent(fs::path(a), fs::path(b)); }

TEST(FieldModelCatalog, FindsShippedDataByDefault) {
  EnvGuard env(std::nullopt);
  EXPECT_TRUE(SameFile(ResolveModelFile("IGRF14"), DataFile("igrf/IGRF14.SHC")));
  EXPECT_TRUE(SameFile(ResolveModelFile("igrf14"), DataFile("igrf/IGRF14.SHC")));  // case-insensitive
  EXPECT_TRUE(SameFile(ResolveModelFile("WMM2020"), DataFile("wmm/WMM2020.COF")));
  EXPECT_TRUE(SameFile(ResolveModelFile("WMM2015v2"), DataFile("wmm/WMM2015v2.COF")));
  EXPECT_EQ(LoadModel("IGRF14")->max_degree(), 13);
}

TEST(FieldModelCatalog, SearchPathOrder) {
  magsim_test::TempDir env_dir;
  EnvGuard env(env_dir.path().string());
  const auto dirs = DataSearchPath("/explicit/dir");
  ASSERT_EQ(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/explicit/dir");
  EXPECT_EQ(dirs[1], env_dir.path().string());
  // This test executable lives in <build>/tests/fieldmodels/, so "its" installed data directory is
  // <build>/tests/share/magsim/data (which does not exist; it is listed all the same).
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(dirs[2], (exe.parent_path().parent_path() / "share" / "magsim" / "data").string());
  EXPECT_EQ(dirs[3], std::string(MAGSIM_SOURCE_DIR) + "/data");
  EXPECT_TRUE(SameFile(dirs[3], magsim_test::DataDir()));
  EXPECT_EQ(DataSearchPath("").size(), 3u);  // no explicit directory
  for (const auto& dir : dirs) EXPECT_EQ(dir.find("shared"), std::string::npos) << dir;  // nothing outside the project
}

TEST(FieldModelCatalog, UnknownNameListsEveryPlaceLookedAt) {
  magsim_test::TempDir explicit_dir, env_dir;
  EnvGuard env(env_dir.path().string());
  try {
    ResolveModelFile("NOPE99", explicit_dir.path().string());
    ADD_FAILURE() << "unknown model resolved";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("NOPE99"), std::string::npos) << msg;
    for (const auto& dir : DataSearchPath(explicit_dir.path().string())) {
      for (const char* candidate : {"igrf/NOPE99.SHC", "wmm/NOPE99.COF", "NOPE99.SHC", "NOPE99.COF"}) {
        const std::string where = (fs::path(dir) / candidate).string();
        EXPECT_NE(msg.find(where), std::string::npos) << "missing " << where << " in:\n" << msg;
      }
    }
    EXPECT_NE(msg.find("MAGSIM_DATA_DIR"), std::string::npos) << msg;  // tells the user how to fix it
  }
}

TEST(FieldModelCatalog, ExplicitDirectoryComesFirst) {
  magsim_test::TempDir explicit_dir, env_dir;
  const std::string mine = explicit_dir.Write("igrf/IGRF14.SHC", TinyShc(-1.0));
  env_dir.Write("igrf/IGRF14.SHC", TinyShc(-2.0));
  EnvGuard env(env_dir.path().string());
  EXPECT_TRUE(SameFile(ResolveModelFile("IGRF14", explicit_dir.path().string()), mine));
  // Also the flat layout and a lower-case file name.
  magsim_test::TempDir flat;
  const std::string flat_file = flat.Write("wmm2020.cof", magsim_test::ReadText(DataFile("wmm/WMM2020.COF")));
  EXPECT_TRUE(SameFile(ResolveModelFile("WMM2020", flat.path().string()), flat_file));
  // An explicit directory without the model falls through to the next places.
  magsim_test::TempDir empty;
  EXPECT_TRUE(SameFile(ResolveModelFile("IGRF14", empty.path().string()), env_dir.File("igrf/IGRF14.SHC")));
}

TEST(FieldModelCatalog, EnvironmentVariableComesBeforeTheDefaults) {
  magsim_test::TempDir env_dir;
  const std::string mine = env_dir.Write("igrf/IGRF14.SHC", TinyShc(-3.0));
  {
    EnvGuard env(env_dir.path().string());
    EXPECT_TRUE(SameFile(ResolveModelFile("IGRF14"), mine));
    EXPECT_EQ(LoadModel("IGRF14")->At(2002.0).g(1, 0), -3.0);  // the tiny file was read
  }
  {
    EnvGuard env{std::string()};  // empty value = not set
    EXPECT_TRUE(SameFile(ResolveModelFile("IGRF14"), DataFile("igrf/IGRF14.SHC")));
  }
}

TEST(FieldModelCatalog, PathsAreUsedAsGiven) {
  EnvGuard env(std::nullopt);
  EXPECT_TRUE(LooksLikePath("some/dir/x"));
  EXPECT_TRUE(LooksLikePath("x.shc"));
  EXPECT_TRUE(LooksLikePath("X.COF"));
  EXPECT_FALSE(LooksLikePath("IGRF14"));
  EXPECT_EQ(ResolveModelFile(DataFile("wmm/WMM2025.COF")), DataFile("wmm/WMM2025.COF"));
  try {
    ResolveModelFile("/no/such/file.SHC");
    ADD_FAILURE() << "missing path accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/file.SHC"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ResolveModelFile(""), InputError);
  // Loaded once per process and shared.
  EXPECT_EQ(LoadModel(DataFile("wmm/WMM2025.COF")).get(), LoadModel(DataFile("wmm/WMM2025.COF")).get());
}

}  // namespace
}  // namespace magsim
