# tests for sim/io/: number text, the strict YAML reader, progress, signals, replaced output directories
magsim_add_test(general_format_test general_format_test.cpp LIBS magsim_cli)
magsim_add_test(yaml_reader_test yaml_reader_test.cpp LIBS magsim_io)
magsim_add_test(progress_test progress_test.cpp LIBS magsim_cli)
magsim_add_test(interrupt_test interrupt_test.cpp LIBS magsim_cli)
add_dependencies(interrupt_test magsim)  # runs the built binary
magsim_add_test(output_directory_test output_directory_test.cpp LIBS magsim_cli)
add_dependencies(output_directory_test magsim)  # the kill and signal cases run the built binary
