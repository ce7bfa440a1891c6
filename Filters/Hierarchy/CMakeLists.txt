set(classes
  vtkMIMeshBlend
  vtkMIMeshCompleteBaseMesh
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
  vtkMIMeshTextureAtlas
  vtkMIMeshMapDistortion
  vtkMIMeshOptimizeCorrespondence)
# vtkMIMeshLocalFit: the local fitting's error and refinement (private: vtkMIMeshFit's);
# vtkMIMeshPatchTriangles: each patch's triangles in its base face (the fit's and the bake's);
# vtkMIMeshInputLocator: each input's point location in the parameter domain (the fit's and
# the correspondence stage's); vtkMIMeshLevelCut: one level's cut with rings and colours (the
# correspondence stage's); vtkMIMeshSurfaceWalk: each input as one surface to walk on, and
# vtkMIMeshAgreeMaps and vtkMIMeshApproximateInputs: the stage's agreement and approximation
# modes.
vtk_module_add_module(MIMesh::FiltersHierarchy CLASSES ${classes}
  PRIVATE_HEADERS vtkMIMeshLocalFit.h vtkMIMeshPatchTriangles.h vtkMIMeshInputLocator.h
    vtkMIMeshLevelCut.h vtkMIMeshSurfaceWalk.h vtkMIMeshAgreeMaps.h vtkMIMeshApproximateInputs.h
  SOURCES vtkMIMeshLocalFit.cxx vtkMIMeshInputLocator.cxx vtkMIMeshLevelCut.cxx
    vtkMIMeshSurfaceWalk.cxx vtkMIMeshAgreeMaps.cxx vtkMIMeshApproximateInputs.cxx)
# Eigen (the alignment's least-squares similarity) stays private to this module.
vtk_module_link(MIMesh::FiltersHierarchy PRIVATE Eigen3::Eigen)
# The map blend's normalization loop calls sqrt on values >= 0 only: without errno to set, the
# compiler vectorizes it (Testing/Benchmarks/README.md, the normal maps' speed).
set_source_files_properties(vtkMIMeshNormalMapBlend.cxx PROPERTIES COMPILE_OPTIONS -fno-math-errno)
