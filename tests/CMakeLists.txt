# GoogleTest suite under ctest; end-to-end tests run the CLI from build/bin.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(plaster_tests
  test_hex_element.cpp
  test_quality.cpp
  test_io.cpp
  test_cli.cpp
  test_merge.cpp
  test_surface.cpp
  test_mesh_e2e.cpp
  test_bad_inputs.cpp
  test_formats.cpp
  test_self_check.cpp
  test_optimise.cpp
  test_collisions.cpp
  test_tetgen_process.cpp
  test_void_fill.cpp
  test_layers.cpp
  test_feature_curves.cpp
  test_feature_angles.cpp)
target_link_libraries(plaster_tests PRIVATE plaster_test_support plaster_mesher plaster_front plaster_merge plaster_io plaster_core GTest::gtest
  GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX CGAL::CGAL)
add_dependencies(plaster_tests plaster)
gtest_discover_tests(plaster_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# cmake --install and find_package(plaster) from another project (tests/install/example).
add_test(NAME Install.FindPackageFromAnotherProject
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_scratch)
set_tests_properties(Install.FindPackageFromAnotherProject PROPERTIES TIMEOUT 600)
