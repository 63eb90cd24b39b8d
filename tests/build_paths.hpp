#pragma once
/// Where the tests find the repository and the build tree. The two paths live in one small object
/// (build_paths.cpp) rather than in a -D flag on every test, so that a test's compiler command does
/// not depend on where the checkout is, and the compiler cache (ccache, scripts/build.sh) serves
/// the tests of any clone. magsim_add_test force-includes this header into every test.
namespace magsim_test {
extern const char* const kSourceDir;  ///< the repository root
extern const char* const kBinaryDir;  ///< the CMake build directory
}  // namespace magsim_test

#define MAGSIM_SOURCE_DIR ::magsim_test::kSourceDir
#define MAGSIM_BINARY_DIR ::magsim_test::kBinaryDir
