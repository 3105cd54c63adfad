add_library(plaster_front
  prepare_surface.cpp
  quad_front.cpp
  layers.cpp
  collisions.cpp
  feature_curves.cpp
  feature_angles.cpp)
target_link_libraries(plaster_front PUBLIC plaster_core PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX fmt::fmt)
