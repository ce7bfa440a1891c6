set(classes
  vtkMIMeshArrayNames
  vtkMIMeshBaseTopology
  vtkMIMeshCheck
  vtkMIMeshParameterize
  vtkMIMeshPatchPartition
  vtkMIMeshProposeBaseMesh)
vtk_module_add_module(MIMesh::FiltersCore CLASSES ${classes})
# Eigen stays private to this module.
vtk_module_link(MIMesh::FiltersCore PRIVATE Eigen3::Eigen)
