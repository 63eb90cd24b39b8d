include(GoogleTest)

# The repository and build paths, compiled once (build_paths.hpp says why).
add_library(magsim_test_paths STATIC build_paths.cpp)
target_compile_definitions(magsim_test_paths PRIVATE MAGSIM_SOURCE_DIR_STRING="${MAGSIM_SOURCE_DIR}"
                                                     MAGSIM_BINARY_DIR_STRING="${CMAKE_BINARY_DIR}")

# magsim_add_test(<name> <source> [LIBS ...]): one GoogleTest executable, its cases registered with CTest.
# Tests find the shipped coefficient files (data/) and test values (tests/data/) through
# MAGSIM_SOURCE_DIR (build_paths.hpp, force-included).
function(magsim_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} magsim_test_paths GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_options(${name} PRIVATE -include build_paths.hpp)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(fieldmodels)
add_subdirectory(orbits)
add_subdirectory(environment)
add_subdirectory(dynamics)
add_subdirectory(sensors)
add_subdirectory(estimation)
add_subdirectory(control)
add_subdirectory(sim)

# The shipped coefficient files and test values are the official bytes (data/SHA256SUMS).
add_test(NAME data_checksums COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/data_checksums_test.sh ${MAGSIM_SOURCE_DIR})
# docs/configuration.md is what `magsim config-reference` generates.
add_test(NAME configuration_doc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/configuration_doc_test.sh $<TARGET_FILE:magsim>
         ${MAGSIM_SOURCE_DIR})
# `cmake --install` into a temporary prefix, moved, run from outside the repository.
add_test(NAME install_relocatable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
         $<TARGET_FILE:magsim> ${CMAKE_CURRENT_BINARY_DIR}/install_test)
if(MAGSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
