# magsim_io: Files and terminal, with no knowledge of the simulation: YAML reading with located
# errors, JSON writing, %.Ng number text, atomic files and replaced output directories, signal
# cleanup, Ctrl-C handling, progress display, writer-thread placement, the version string.
add_library(magsim_io
  atomic_file.cpp
  csv.cpp
  general_format.cpp
  interrupt.cpp
  json_writer.cpp
  output_directory.cpp
  progress.cpp
  signal_cleanup.cpp
  thread_placement.cpp
  yaml_reader.cpp
)
target_include_directories(magsim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_io PUBLIC magsim_fieldmodels yaml-cpp)
