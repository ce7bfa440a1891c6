set(classes
  vtkMIMeshArrayNames
  vtkMIMeshCheck)
vtk_module_add_module(MIMesh::FiltersCore CLASSES ${classes})
