# plaster_mesher: void fill, optimisation, self-check and the pipeline; then the CLI.
find_library(TETGEN_LIB tet REQUIRED)
find_path(TETGEN_INCLUDE tetgen.h REQUIRED)

add_library(plaster_mesher
  void_fill.cpp
  tetgen_process.cpp
  self_check.cpp
  mesh_pipeline.cpp)
target_include_directories(plaster_mesher PRIVATE ${TETGEN_INCLUDE})
target_compile_definitions(plaster_mesher PRIVATE TETLIBRARY)
target_link_libraries(plaster_mesher PUBLIC plaster_front plaster_core PRIVATE ${TETGEN_LIB} OpenMP::OpenMP_CXX fmt::fmt)

add_executable(plaster
  cli/main.cpp
  cli/quality_command.cpp
  cli/merge_command.cpp
  cli/surface_command.cpp
  cli/mesh_command.cpp
  cli/validators.cpp)
target_link_libraries(plaster PRIVATE plaster_mesher plaster_front plaster_merge plaster_io plaster_core
  CLI11::CLI11 fmt::fmt)
