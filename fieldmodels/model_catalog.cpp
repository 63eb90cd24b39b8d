#include "model_catalog.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "coefficient_files.hpp"
#include "core/input_error.hpp"

#ifndef MAGSIM_SOURCE_DIR
#error "MAGSIM_SOURCE_DIR must be defined by the build"
#endif

namespace magsim {
namespace fs = std::filesystem;
namespace {

std::string Upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// A regular file in `dir` whose name equals `file_name` ignoring case.
std::string FindIgnoringCase(const fs::path& dir, const std::string& file_name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  const fs::path exact = dir / file_name;
  if (fs::is_regular_file(exact, ec)) return exact.string();
  const std::string wanted = Upper(file_name);
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && Upper(entry.path().filename().string()) == wanted) return entry.path().string();
  }
  return "";
}

std::mutex g_installed_mutex;
std::string g_installed_data_dir;  // SetInstalledDataDir; empty: relative to the executable

}  // namespace

void SetInstalledDataDir(std::string dir) {
  std::lock_guard lock(g_installed_mutex);
  g_installed_data_dir = fs::path(std::move(dir)).lexically_normal().string();
}

std::string InstalledDataDir() {
  {
    std::lock_guard lock(g_installed_mutex);
    if (!g_installed_data_dir.empty()) return g_installed_data_dir;
  }
  // Found from the running executable, not from a configured prefix, so that a relocated
  // installation (the whole prefix moved or copied elsewhere) still finds its data.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return "";
  return (exe.parent_path().parent_path() / "share" / "magsim" / "data").lexically_normal().string();
}

std::vector<std::string> DataSearchPath(const std::string& explicit_dir) {
  std::vector<std::string> dirs;
  if (!explicit_dir.empty()) dirs.push_back(explicit_dir);
  if (const char* env = std::getenv("MAGSIM_DATA_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  if (std::string installed = InstalledDataDir(); !installed.empty()) dirs.push_back(std::move(installed));
  dirs.push_back(std::string(MAGSIM_SOURCE_DIR) + "/data");
  return dirs;
}

bool LooksLikePath(const std::string& s) {
  const std::string u = Upper(s);
  return s.find('/') != std::string::npos || u.ends_with(".SHC") || u.ends_with(".COF");
}

std::string ResolveModelFile(const std::string& name_or_path, const std::string& explicit_dir) {
  if (name_or_path.empty()) throw InputError("model: empty model name");
  std::error_code ec;
  if (LooksLikePath(name_or_path)) {
    if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
    throw InputError("model file " + QuoteForMessage(name_or_path) + " does not exist or is not a regular file");
  }
  std::string tried;
  for (const auto& dir : DataSearchPath(explicit_dir)) {
    for (const auto& [sub, ext] : {std::pair{"igrf", ".SHC"}, {"wmm", ".COF"}, {"", ".SHC"}, {"", ".COF"}}) {
      const fs::path where = std::string(sub).empty() ? fs::path(dir) : fs::path(dir) / sub;
      if (auto found = FindIgnoringCase(where, name_or_path + ext); !found.empty()) return found;
      tried += "\n  " + ClipForMessage((where / (name_or_path + ext)).string());
    }
  }
  throw InputError("model " + QuoteForMessage(name_or_path) + ": no coefficient file found; looked for" + tried +
                   "\n(set --data-dir or MAGSIM_DATA_DIR to the folder holding igrf/ and wmm/)");
}

std::shared_ptr<const CoefficientModel> LoadModel(const std::string& name_or_path, const std::string& explicit_dir) {
  const std::string path = ResolveModelFile(name_or_path, explicit_dir);
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const CoefficientModel>> cache;
  const std::string key = fs::weakly_canonical(path).string();
  std::lock_guard lock(mutex);
  auto& slot = cache[key];
  if (!slot) slot = std::make_shared<const CoefficientModel>(ReadCoefficientFile(path));
  return slot;
}

}  // namespace magsim
