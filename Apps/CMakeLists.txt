add_executable(mimesh mimesh.cxx)
# Offscreen rendering: the GLX shim and libOSMesa must come first in the link order.
mimesh_link_offscreen(mimesh)
target_link_libraries(mimesh PRIVATE
  MIMesh::FiltersCore MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::RenderingOffscreen
  VTK::FiltersCore VTK::ImagingCore VTK::CommonDataModel VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2 VTK::InteractionStyle
  CLI11::CLI11 nlohmann_json::nlohmann_json mimesh_warnings)
vtk_module_autoinit(TARGETS mimesh MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)
