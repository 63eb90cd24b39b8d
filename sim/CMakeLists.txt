# sim/ is split by role, one library per folder, each depending only on the ones listed before it:
#   io/         files and terminal (no knowledge of the simulation)
#   config/     the scenario configuration, its YAML loader, echoes and reference
#   engine/     scenario configuration and the closed loop (environment, loop stages, metrics)
#   outputs/    what a run writes (logs, summaries, effort table, run-and-write driver)
#   studies/    `magsim study` (orbit sampling + the papers' studies)
#   montecarlo/ `magsim mc` campaigns
#   cli/        the command line (field, run, orbit subcommands; main.cpp)
add_subdirectory(io)
add_subdirectory(config)
add_subdirectory(engine)
add_subdirectory(outputs)
add_subdirectory(studies)
add_subdirectory(montecarlo)
add_subdirectory(cli)
