add_executable(magsim_bench main.cpp field_bench.cpp)
target_link_libraries(magsim_bench PRIVATE magsim_fieldmodels benchmark::benchmark GeographicLib::GeographicLib)
