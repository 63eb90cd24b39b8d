# The Python module `magsim` (docs/python.md): the pybind11 extension magsim._magsim (src/) and the
# package around it (magsim/: the Python-side API, its docstrings and type stubs). The build tree's
# package is build/python/magsim (PYTHONPATH=build/python); `cmake --install` puts it into
# <prefix>/lib/python3/dist-packages/magsim, four levels below the prefix, from where the module
# finds <prefix>/share/magsim/data as the binary does from <prefix>/bin.
set(MAGSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/magsim)

pybind11_add_module(_magsim MODULE
  src/module.cpp
  src/field_binding.cpp
  src/run_binding.cpp
  src/python_yaml.cpp
  src/signals.cpp
  src/mc_binding.cpp
)
target_include_directories(_magsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
target_link_libraries(_magsim PRIVATE magsim_cli magsim_outputs magsim_montecarlo magsim_engine)
set_target_properties(_magsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MAGSIM_PYTHON_PACKAGE_DIR})
# The libraries' symbols stay inside the module (only PyInit__magsim is exported): calls between them
# are then bound at link time, direct as in the executable, instead of going through the PLT.
target_link_options(_magsim PRIVATE -Wl,--exclude-libs,ALL)

foreach(file __init__.py __init__.pyi py.typed)
  configure_file(magsim/${file} ${MAGSIM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

set(MAGSIM_PYTHON_INSTALL_DIR lib/python3/dist-packages/magsim)
install(TARGETS _magsim LIBRARY DESTINATION ${MAGSIM_PYTHON_INSTALL_DIR})
install(FILES magsim/__init__.py magsim/__init__.pyi magsim/py.typed
        DESTINATION ${MAGSIM_PYTHON_INSTALL_DIR})

if(MAGSIM_BUILD_TESTS)
  # pytest from Debian, with the build tree's package first on the path. Exit status 5 (no test
  # collected) fails like any other non-zero status: a silently empty suite must not pass.
  add_test(NAME python_tests
           COMMAND ${MAGSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MAGSIM_CLI=$<TARGET_FILE:magsim>;MAGSIM_BUILD_DIR=${CMAKE_BINARY_DIR};MPLBACKEND=Agg"
    TIMEOUT 600)
  add_test(NAME python_example_degree_sweep
           COMMAND ${MAGSIM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/degree_sweep.py
                   --duration-s 600 --output ${CMAKE_CURRENT_BINARY_DIR}/degree_sweep.png)
  set_tests_properties(python_example_degree_sweep PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MPLBACKEND=Agg" TIMEOUT 300)
endif()
