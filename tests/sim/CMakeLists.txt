# tests for sim/ (magsim_add_test), one folder per library of sim/.
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(outputs)
add_subdirectory(studies)
add_subdirectory(montecarlo)
add_subdirectory(cli)
