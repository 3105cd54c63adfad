# Helpers shared by the tests and the benchmarks: random hexes, the VTK oracle, running the CLI.
add_library(plaster_test_support STATIC
  random_hex.cpp vtk_reference.cpp run_command.cpp cad_exports.cpp coordinate_planes.cpp)
target_compile_definitions(plaster_test_support PUBLIC
  PLASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_include_directories(plaster_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plaster_test_support PUBLIC plaster_core
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersVerdict VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS plaster_test_support MODULES VTK::IOXML VTK::IOLegacy VTK::FiltersVerdict)

