set(classes
  vtkMIMeshBlend
  vtkMIMeshExtractLevel
  vtkMIMeshFit
  vtkMIMeshHierarchy
  vtkMIMeshMapDistortion
  vtkMIMeshOptimizeCorrespondence)
# vtkMIMeshLocalFit: the local fitting's error and refinement (private: vtkMIMeshFit's);
# vtkMIMeshInputLocator: each input's point location in the parameter domain (the fit's and
# the correspondence stage's); vtkMIMeshLevelCut: one level's cut with rings and colours (the
# correspondence stage's).
vtk_module_add_module(MIMesh::FiltersHierarchy CLASSES ${classes}
  PRIVATE_HEADERS vtkMIMeshLocalFit.h vtkMIMeshInputLocator.h vtkMIMeshLevelCut.h
  SOURCES vtkMIMeshLocalFit.cxx vtkMIMeshInputLocator.cxx vtkMIMeshLevelCut.cxx)
# Eigen (the alignment's least-squares similarity) stays private to this module.
vtk_module_link(MIMesh::FiltersHierarchy PRIVATE Eigen3::Eigen)
