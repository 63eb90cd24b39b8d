include(GoogleTest)

# magsim_add_test(<name> <source> [LIBS ...]): one GoogleTest executable, its cases registered with CTest.
# Tests find the shared coefficient files through MAGSIM_SOURCE_DIR (../shared/data beside the repo).
function(magsim_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE MAGSIM_SOURCE_DIR="${MAGSIM_SOURCE_DIR}"
                                             MAGSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(fieldmodels)
add_subdirectory(dynamics)
add_subdirectory(sensors)
add_subdirectory(control)
add_subdirectory(sim)
