set(classes
  vtkMIMeshSyntheticPair)
vtk_module_add_module(MIMesh::FiltersSynthetic CLASSES ${classes})
# CGAL (isotropic remeshing, AABB tree) stays private to this module; its exact predicates
# need -frounding-math with GCC.
vtk_module_link(MIMesh::FiltersSynthetic PRIVATE CGAL::CGAL)
vtk_module_compile_options(MIMesh::FiltersSynthetic PRIVATE -frounding-math)
