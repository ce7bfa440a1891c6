set(classes
  vtkMIMeshArrayNames
  vtkMIMeshBaseTopology
  vtkMIMeshCheck
  vtkMIMeshExactGeodesic
  vtkMIMeshMessage
  vtkMIMeshParameterize
  vtkMIMeshPatchPartition
  vtkMIMeshProposeBaseMesh
  vtkMIMeshSurfaceDistance
  vtkMIMeshUntangleBaseMesh)
vtk_module_add_module(MIMesh::FiltersCore CLASSES ${classes} HEADERS vtkMIMeshRefusal.h)
# Eigen and CGAL stay private to this module; CGAL's exact predicates need -frounding-math.
vtk_module_link(MIMesh::FiltersCore PRIVATE Eigen3::Eigen CGAL::CGAL)
set_source_files_properties(vtkMIMeshExactGeodesic.cxx PROPERTIES COMPILE_OPTIONS -frounding-math)
set_source_files_properties(vtkMIMeshSurfaceDistance.cxx PROPERTIES COMPILE_OPTIONS -frounding-math)
