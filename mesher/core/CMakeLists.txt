add_library(plaster_core
  hex_element.cpp
  hex_faces.cpp
  quality.cpp)
target_include_directories(plaster_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plaster_core PUBLIC Eigen3::Eigen OpenMeshCore)
