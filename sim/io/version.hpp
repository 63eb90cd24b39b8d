#pragma once
/// magsim's version, as `--version` prints it and summary.json records it (keep in step with
/// `project(magsim VERSION …)` in CMakeLists.txt).
namespace magsim {

inline constexpr const char* kMagsimVersion = "0.1.0";

}  // namespace magsim
