add_library(magsim_sim
  atomic_file.cpp
  field_command.cpp
)
target_include_directories(magsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(magsim_sim PUBLIC magsim_fieldmodels CLI11::CLI11)

add_executable(magsim main.cpp)
target_link_libraries(magsim PRIVATE magsim_sim)
