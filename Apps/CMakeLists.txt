# The command line, built twice from one set of sources: mimesh_render has every subcommand
# and the offscreen rendering (OSMesa and its LLVM, about 0.1 s to load); mimesh has the same
# subcommands without that link and runs `render` and `plot` by executing mimesh_render, so
# that `build`, `check`, `error` and the rest start without loading it. mimeshCommandLine.h
# says which file holds which subcommands.
set(mimesh_cli_sources
  mimesh.cxx
  mimeshCommandLine.cxx
  mimeshMeshCommands.cxx
  mimeshBuildCommands.cxx
  mimeshFileCommands.cxx
  mimeshMorphCommands.cxx
  mimeshBakeCommands.cxx
  mimeshExportCommands.cxx)

add_executable(mimesh_render ${mimesh_cli_sources})
target_compile_definitions(mimesh_render PRIVATE MIMESH_CLI_RENDERING=1)
# Offscreen rendering: the GLX shim and libOSMesa must come first in the link order.
mimesh_link_offscreen(mimesh_render)
target_link_libraries(mimesh_render PRIVATE
  MIMesh::FiltersCore MIMesh::FiltersHierarchy MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::RenderingOffscreen
  VTK::FiltersCore VTK::ImagingCore VTK::CommonDataModel VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2 VTK::InteractionStyle
  CLI11::CLI11 nlohmann_json::nlohmann_json mimesh_warnings)
vtk_module_autoinit(TARGETS mimesh_render MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)

add_executable(mimesh ${mimesh_cli_sources})
target_compile_definitions(mimesh PRIVATE MIMESH_CLI_RENDERING=0)
target_link_libraries(mimesh PRIVATE
  MIMesh::FiltersCore MIMesh::FiltersHierarchy MIMesh::FiltersPipeline MIMesh::IOCore
  VTK::FiltersCore VTK::ImagingCore VTK::CommonDataModel VTK::CommonCore
  CLI11::CLI11 nlohmann_json::nlohmann_json mimesh_warnings)
target_link_options(mimesh PRIVATE -Wl,--as-needed)
add_dependencies(mimesh mimesh_render)
