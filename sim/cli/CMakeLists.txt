# magsim_cli: The command line: one file per subcommand (field, run, orbit, config-reference); main.cpp
# dispatches to them and to the study and mc subcommands.
add_library(magsim_cli
  field_command.cpp
  field_request.cpp
  orbit_command.cpp
  run_command.cpp
  reference_command.cpp
)
target_include_directories(magsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_cli PUBLIC magsim_outputs magsim_engine magsim_io magsim_environment CLI11::CLI11)

add_executable(magsim main.cpp)
# Built as build/sim/magsim, where the scripts, tests and README have always found it.
set_target_properties(magsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sim)
target_link_libraries(magsim PRIVATE magsim_cli magsim_studies magsim_montecarlo)
# The binary finds its data at <dir of the executable>/../share/magsim/data (fieldmodels/model_catalog.hpp),
# so these destinations must stay "bin" and "share/magsim/data" (top-level install rules).
install(TARGETS magsim RUNTIME DESTINATION bin)
