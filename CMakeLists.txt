# plaster: closed surface -> conforming all-hex mesh (plastering + energy merge + TetGen core).
cmake_minimum_required(VERSION 3.20)
project(plaster VERSION 0.1.0 LANGUAGES C CXX)  # C: VTK's find of HDF5/MPI needs it

include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PLASTER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PLASTER_BUILD_BENCH "Build the benchmark executables" ON)
# The set-up script builds on the machine that runs plaster, so tuning for it is safe; the energy
# merge's 8-lane Gauss-point arithmetic runs ~1.7× faster with AVX2/AVX-512 than with SSE2.
option(PLASTER_NATIVE "Compile for this machine's CPU (-march=native)" ON)
option(PLASTER_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PLASTER_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOExodus FiltersVerdict)
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_compile_options(-Wall -Wextra)
if(PLASTER_NATIVE)
  add_compile_options(-march=native)
  # GCC 12's AVX-512 intrinsics start from _mm512_undefined_pd(), which -Wmaybe-uninitialized
  # reports in every file using Eigen (avx512fintrin.h, '__Y'): a false positive.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(PLASTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(mesher/core)   # plaster_core: HexMesh, hex element maths, quality (leaf)
add_subdirectory(io)            # plaster_io: surfaces and hex meshes in and out  (-> core)
add_subdirectory(merge)         # plaster_merge: energy-based merge of hexes       (-> core)
add_subdirectory(front)         # plaster_front: surface preparation, plastering   (-> merge, core)
add_subdirectory(mesher)        # plaster_mesher + the CLI                   (-> front, io, core)

# cmake --install: the CLI, the libraries, their headers (under include/plaster, same relative paths
# as in the source tree) and a package config, so another project can find_package(plaster).
include(CMakePackageConfigHelpers)
foreach(stage core io merge front mesher)
  set_target_properties(plaster_${stage} PROPERTIES EXPORT_NAME ${stage})
endforeach()
install(TARGETS plaster plaster_core plaster_io plaster_merge plaster_front plaster_mesher
  EXPORT plasterTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY mesher io merge front DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/plaster
  FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
set(PLASTER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/plaster)
install(EXPORT plasterTargets NAMESPACE plaster:: DESTINATION ${PLASTER_CMAKE_DIR})
configure_package_config_file(cmake/plasterConfig.cmake.in ${CMAKE_BINARY_DIR}/plasterConfig.cmake
  INSTALL_DESTINATION ${PLASTER_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/plasterConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/plasterConfig.cmake ${CMAKE_BINARY_DIR}/plasterConfigVersion.cmake
  DESTINATION ${PLASTER_CMAKE_DIR})

if(PLASTER_BUILD_TESTS OR PLASTER_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(PLASTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLASTER_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
if(PLASTER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
