add_library(plaster_core
  float_spacing.cpp
  hex_element.cpp
  hex_faces.cpp
  optimise.cpp
  point_text.cpp
  quality.cpp
  surface_mesh.cpp)
target_include_directories(plaster_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/plaster>)
# OpenMP: the optimiser moves the nodes of one colour in parallel; the quality summary scores blocks of hexes in parallel.
target_link_libraries(plaster_core PUBLIC Eigen3::Eigen OpenMeshCore PRIVATE OpenMP::OpenMP_CXX fmt::fmt)
if(PLASTER_SANITIZE)
  # The sanitised static libraries need the sanitiser runtimes in whatever links them (also an
  # installed copy's consumers, through the exported target).
  target_link_options(plaster_core PUBLIC -fsanitize=address,undefined)
endif()
