# magsim_outputs: What a run writes: streaming loop logs (writer thread), summary.json and
# summary.csv, the effort table, and the run-and-write driver used by run, study and mc.
add_library(magsim_outputs
  async_loop_logs.cpp
  run_outputs.cpp
  run_writer.cpp
  orbit_table.cpp
)
target_include_directories(magsim_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(magsim_outputs PUBLIC magsim_engine magsim_io)
