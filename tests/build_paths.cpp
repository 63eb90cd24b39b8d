// The two paths of build_paths.hpp, from the -D flags CMake sets on this file alone.
namespace magsim_test {
extern const char* const kSourceDir;
extern const char* const kBinaryDir;
const char* const kSourceDir = MAGSIM_SOURCE_DIR_STRING;
const char* const kBinaryDir = MAGSIM_BINARY_DIR_STRING;
}  // namespace magsim_test
