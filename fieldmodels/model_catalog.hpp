#pragma once
/// Finds coefficient files by model name (`IGRF14`, `WMM2025`, …) or path.
///
/// Search order for a name: `--data-dir` (the explicit argument), then $MAGSIM_DATA_DIR, then the
/// installed data directory `<dir of the executable>/../share/magsim/data` (where `cmake --install`
/// puts them; for the Python module, the same directory found from the package's location, see
/// SetInstalledDataDir), then `<repo>/data` (the files the repository ships, data/README.md).
/// In each directory the file is looked for as `igrf/NAME.SHC`, `wmm/NAME.COF`, `NAME.SHC`, `NAME.COF`
/// (names compare case-insensitively).
#include <memory>
#include <string>
#include <vector>

#include "coefficients.hpp"

namespace magsim {

/// `<dir of the running executable>/../share/magsim/data`, normalised ("" if the executable's
/// path cannot be read), or the directory SetInstalledDataDir named. It need not exist.
std::string InstalledDataDir();

/// For magsim loaded as a library into another program (the Python module inside python3, whose
/// executable is not magsim's): the data directory of the installation the library belongs to,
/// found by the library relative to its own file. Replaces the executable-relative directory;
/// called once, before any model is loaded.
void SetInstalledDataDir(std::string dir);

/// The directories searched, in order; `explicit_dir` may be empty.
std::vector<std::string> DataSearchPath(const std::string& explicit_dir);

/// True when `name_or_path` names a file (contains a path separator or ends in .SHC/.COF).
bool LooksLikePath(const std::string& name_or_path);

/// Resolves a model name or path to an existing file; throws InputError listing every place tried.
std::string ResolveModelFile(const std::string& name_or_path, const std::string& explicit_dir = "");

/// Resolves and reads; files are parsed once per process and shared.
std::shared_ptr<const CoefficientModel> LoadModel(const std::string& name_or_path,
                                                  const std::string& explicit_dir = "");

}  // namespace magsim
