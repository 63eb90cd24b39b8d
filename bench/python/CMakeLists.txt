# _magsim_bench: a pybind11 module for benchmarking only, never installed. It runs the timed passes of
# BM_FieldBatch and BM_FieldGeodeticNed (../field_bench_work.hpp, the same code as magsim_bench) inside
# the Python process, so that python/bench/bench_python.py can pair each magsim.field call with its
# C++ comparator a fraction of a second apart. Built into build/bench/python (not on the magsim
# package's path; the script adds it). Compiled and linked as the magsim module is (python/CMakeLists.txt).
pybind11_add_module(_magsim_bench MODULE field_comparator_module.cpp)
target_include_directories(_magsim_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(_magsim_bench PRIVATE magsim_fieldmodels benchmark::benchmark)
set_target_properties(_magsim_bench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_options(_magsim_bench PRIVATE -Wl,--exclude-libs,ALL)

if(MAGSIM_BUILD_TESTS)
  # A smoke run of the whole script at small sizes, so that it keeps working: it checks that the
  # script completes and prints its ratio lines (numbers, not nan), never how fast anything is.
  add_test(NAME python_bench_smoke
           COMMAND ${MAGSIM_PYTHON_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/bench/bench_python.py
                   --build ${CMAKE_BINARY_DIR} --points 20000 --repetitions 3)
  set_tests_properties(python_bench_smoke PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    PASS_REGULAR_EXPRESSION "paired ratio magsim.field / in-process BM_FieldBatch/13: median [0-9.]+, IQR [0-9.]+–[0-9.]+.*run core \\(wall_time_s\\): .* ratio [0-9.]+"
    FAIL_REGULAR_EXPRESSION "Traceback;[^a-z]nan[^a-z];[^a-z]inf[^a-z]"
    TIMEOUT 300)
endif()
