# tests for fieldmodels/ (magsim_add_test)
# Shared helpers: test_support.hpp (data paths, temp dirs, file mutation, running the magsim binary).

magsim_add_test(wmm_official_test wmm_official_test.cpp LIBS magsim_fieldmodels)
add_dependencies(wmm_official_test magsim)  # also runs the official values through `magsim field`
magsim_add_test(gauss_recursion_test gauss_recursion_test.cpp LIBS magsim_fieldmodels)
magsim_add_test(closed_forms_test closed_forms_test.cpp LIBS magsim_fieldmodels)
magsim_add_test(physics_test physics_test.cpp LIBS magsim_fieldmodels)
magsim_add_test(coefficient_files_test coefficient_files_test.cpp LIBS magsim_fieldmodels)
magsim_add_test(model_catalog_test model_catalog_test.cpp LIBS magsim_fieldmodels)

# GeographicLib is the independent comparator of frames_test only. Debian ships a find module, not a
# package config; the top-level CMakeLists may already provide the imported target.
if(NOT TARGET GeographicLib::GeographicLib)
  list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib /usr/local/share/cmake/geographiclib)
  find_package(GeographicLib REQUIRED)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
  target_include_directories(GeographicLib::GeographicLib INTERFACE ${GeographicLib_INCLUDE_DIRS})
endif()
magsim_add_test(frames_test frames_test.cpp LIBS magsim_fieldmodels GeographicLib::GeographicLib)
magsim_add_test(field_allocation_test field_allocation_test.cpp LIBS magsim_fieldmodels)
