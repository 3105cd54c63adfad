add_library(plaster_merge
  strain_energy.cpp
  conjugate_gradient.cpp
  merge.cpp)
target_link_libraries(plaster_merge PUBLIC plaster_core)
