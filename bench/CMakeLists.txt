add_executable(magsim_bench main.cpp field_bench.cpp run_bench.cpp montecarlo_bench.cpp orbit_bench.cpp modes_bench.cpp
                            laws_bench.cpp estimation_bench.cpp environment_bench.cpp tle_catalog_bench.cpp
                            yaml_bench.cpp)
target_link_libraries(magsim_bench PRIVATE magsim_fieldmodels magsim_cli benchmark::benchmark
                                           GeographicLib::GeographicLib)
target_link_libraries(magsim_bench PRIVATE magsim_montecarlo magsim_control_laws magsim_estimation magsim_sensors
                                           magsim_environment magsim_disturbances)
target_compile_definitions(magsim_bench PRIVATE MAGSIM_SOURCE_DIR="${MAGSIM_SOURCE_DIR}")

# The in-process comparator of the Python module's benchmark (python/bench/bench_python.py): only when
# both the benchmarks and the Python module are built.
if(MAGSIM_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
