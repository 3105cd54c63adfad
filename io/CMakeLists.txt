add_library(plaster_io
  atomic_file.cpp
  file_names.cpp
  surface_io.cpp
  hex_mesh_io.cpp
  report.cpp
  html_report.cpp)
target_link_libraries(plaster_io
  PUBLIC plaster_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt CGAL::CGAL VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOExodus)
vtk_module_autoinit(TARGETS plaster_io MODULES VTK::IOXML VTK::IOLegacy VTK::IOExodus)
