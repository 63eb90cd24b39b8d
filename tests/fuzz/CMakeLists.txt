# libFuzzer targets (MAGSIM_FUZZ=ON, clang; with MAGSIM_SANITIZE=ON they run under ASan + UBSan).
# scripts/fuzz.sh [SECONDS] builds and runs them all. Each target also runs once over its committed
# seed corpus as a CTest case (fuzz_<name>_corpus), so a finding added to the corpus stays fixed.
function(magsim_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${MAGSIM_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${name}_corpus COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endfunction()

magsim_add_fuzzer(fuzz_shc LIBS magsim_fieldmodels)
magsim_add_fuzzer(fuzz_cof LIBS magsim_fieldmodels)
magsim_add_fuzzer(fuzz_field_csv LIBS magsim_cli)
magsim_add_fuzzer(fuzz_scenario_yaml LIBS magsim_cli)
magsim_add_fuzzer(fuzz_campaign_spec LIBS magsim_montecarlo)
magsim_add_fuzzer(fuzz_journal LIBS magsim_montecarlo)
magsim_add_fuzzer(fuzz_runs_csv LIBS magsim_montecarlo)
magsim_add_fuzzer(tle_fuzz LIBS magsim_orbits)
magsim_add_fuzzer(fuzz_study_config LIBS magsim_studies)
magsim_add_fuzzer(fuzz_yaml_document LIBS magsim_io)
magsim_add_fuzzer(fuzz_tle_file LIBS magsim_orbits)
