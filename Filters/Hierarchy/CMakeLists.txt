set(classes
  vtkMIMeshBlend
  vtkMIMeshDetails
  vtkMIMeshExtractLevel
  vtkMIMeshFit
  vtkMIMeshHierarchy
  vtkMIMeshInBetweenQuality
  vtkMIMeshInterpolate
  vtkMIMeshPathSet
  vtkMIMeshHierarchyBaseMesh
  vtkMIMeshNormalMapBake
  vtkMIMeshNormalMapBlend
  vtkMIMeshTextureAtlas)
# vtkMIMeshLocalFit: the local fitting's error and refinement (private: vtkMIMeshFit's);
# vtkMIMeshPatchTriangles: each patch's triangles in its base face (the fit's and the bake's).
vtk_module_add_module(MIMesh::FiltersHierarchy CLASSES ${classes}
  PRIVATE_HEADERS vtkMIMeshLocalFit.h vtkMIMeshPatchTriangles.h
  SOURCES vtkMIMeshLocalFit.cxx)
# Eigen (the alignment's least-squares similarity) stays private to this module.
vtk_module_link(MIMesh::FiltersHierarchy PRIVATE Eigen3::Eigen)
