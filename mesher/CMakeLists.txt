# The command-line interface; pipeline stages join here as they land.
add_executable(plaster
  cli/main.cpp
  cli/quality_command.cpp
  cli/merge_command.cpp
  cli/surface_command.cpp)
target_link_libraries(plaster PRIVATE plaster_front plaster_merge plaster_io plaster_core CLI11::CLI11 fmt::fmt)
