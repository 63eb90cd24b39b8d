add_library(magsim_fieldmodels
  coefficients.cpp
  coefficient_files.cpp
  model_catalog.cpp
  spherical_harmonic.cpp
  column_sweep_baseline.cpp
  column_sweep_avx2.cpp
  field_model.cpp
  frames.cpp
  point_fields.cpp
  simplified_dipole.cpp
)
target_include_directories(magsim_fieldmodels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_fieldmodels PUBLIC Eigen3::Eigen magsim_core)
target_compile_definitions(magsim_fieldmodels PRIVATE MAGSIM_SOURCE_DIR="${MAGSIM_SOURCE_DIR}")
# sqrt without errno handling: lets the per-lane sqrt of the batch kernel vectorise (errno is never read).
target_compile_options(magsim_fieldmodels PRIVATE -fno-math-errno)
# The AVX2 copy of the batch kernel (column_sweep.hpp): AVX2 only, no FMA, no contraction of a·b + c,
# so that it rounds exactly as the baseline copy does. Used only on a CPU that has AVX2. With
# MAGSIM_NATIVE both copies are compiled alike, for the build machine.
if(NOT MAGSIM_NATIVE)
  set_source_files_properties(column_sweep_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
endif()
