# magsim_config: the scenario configuration (one struct per section) and the three readers of its
# field lists (core/schema.hpp): the YAML loader, the YAML/JSON echoes of the resolved configuration,
# and the Markdown reference (docs/configuration.md).
add_library(magsim_config
  written_number.cpp
  yaml_loader.cpp
  yaml_echo.cpp
  json_echo.cpp
  markdown_doc.cpp
  scenario_config.cpp
)
target_include_directories(magsim_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_config PUBLIC magsim_io magsim_fieldmodels magsim_orbits magsim_environment magsim_dynamics
                                           magsim_disturbances magsim_control magsim_sensors)
