# mimesh_make_synthetic: the build-time generator of the synthetic ground-truth pairs
# (Data/SyntheticMeshes.cmake runs it; Data/Synthetic.md says what it makes).
add_executable(mimesh_make_synthetic mimesh_make_synthetic.cxx)
target_link_libraries(mimesh_make_synthetic PRIVATE
  MIMesh::FiltersSynthetic MIMesh::IOCore MIMesh::FiltersCore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  CLI11::CLI11 nlohmann_json::nlohmann_json mimesh_warnings)
