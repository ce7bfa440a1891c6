set(classes
  vtkMIMeshBlend
  vtkMIMeshExtractLevel
  vtkMIMeshFit
  vtkMIMeshHierarchy)
vtk_module_add_module(MIMesh::FiltersHierarchy CLASSES ${classes})
