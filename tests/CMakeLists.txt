# GoogleTest suite under ctest; end-to-end tests run the CLI from build/bin.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(plaster_test_support STATIC
  support/random_hex.cpp support/vtk_reference.cpp support/run_command.cpp)
target_compile_definitions(plaster_test_support PUBLIC
  PLASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_include_directories(plaster_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plaster_test_support PUBLIC plaster_core GTest::gtest
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersVerdict VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS plaster_test_support MODULES VTK::IOXML VTK::IOLegacy VTK::FiltersVerdict)

add_executable(plaster_tests
  test_hex_element.cpp
  test_quality.cpp
  test_io.cpp
  test_cli.cpp)
target_link_libraries(plaster_tests PRIVATE plaster_test_support plaster_io plaster_core
  GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(plaster_tests plaster)
gtest_discover_tests(plaster_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
