# Benchmarks: separate executables that print JSON; never run as tests.
add_executable(merge_bench merge_bench.cpp)
target_link_libraries(merge_bench PRIVATE plaster_merge plaster_test_support CLI11::CLI11
  nlohmann_json::nlohmann_json fmt::fmt)

add_executable(surface_bench surface_bench.cpp)
target_link_libraries(surface_bench PRIVATE plaster_front plaster_io plaster_test_support
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

add_executable(mesh_bench mesh_bench.cpp)
target_link_libraries(mesh_bench PRIVATE plaster_test_support CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(mesh_bench plaster)

add_executable(optimise_bench optimise_bench.cpp)
target_link_libraries(optimise_bench PRIVATE plaster_io plaster_core CLI11::CLI11 nlohmann_json::nlohmann_json)
