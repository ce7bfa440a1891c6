set(classes
  vtkMIMeshBlend
  vtkMIMeshExtractLevel
  vtkMIMeshFit
  vtkMIMeshHierarchy)
vtk_module_add_module(MIMesh::FiltersHierarchy CLASSES ${classes})
# Eigen (the alignment's least-squares similarity) stays private to this module.
vtk_module_link(MIMesh::FiltersHierarchy PRIVATE Eigen3::Eigen)
