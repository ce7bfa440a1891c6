set(classes
  vtkMIMeshArrayNames
  vtkMIMeshBaseTopology
  vtkMIMeshCheck
  vtkMIMeshCheckLandmarks
  vtkMIMeshExactGeodesic
  vtkMIMeshMessage
  vtkMIMeshParameterize
  vtkMIMeshPatchLayout
  vtkMIMeshPatchPartition
  vtkMIMeshProposeBaseMesh
  vtkMIMeshSelfIntersections
  vtkMIMeshSuggestLandmarks
  vtkMIMeshSurfaceDistance
  vtkMIMeshUntangleBaseMesh)
# Private helpers (not wrapped, not installed; one topic a file pair): the parameterization's
# ring weights, vector helpers, BiCGSTAB on two right sides and multigrid preconditioner, and
# the patch partition's parts (namespace mimesh::partition): the cut mesh, the curve tracer, the straightener, the construction of
# all curves and the validator. The tracer and the straightener have unit tests of their own
# (Testing/Cxx/TestCurveTracer.cxx, which includes these headers from the source directory).
set(private_classes
  vtkMIMeshBiCGSTAB
  vtkMIMeshCurveNetwork
  vtkMIMeshCurveStraightener
  vtkMIMeshCurveTracer
  vtkMIMeshCutMesh
  vtkMIMeshEdgeGraph
  vtkMIMeshMultigrid
  vtkMIMeshPartitionValidator
  vtkMIMeshRingWeights)
set(private_headers vtkMIMeshKeyIndex.h vtkMIMeshVectorMath.h)
set(private_sources)
foreach(c IN LISTS private_classes)
  list(APPEND private_headers ${c}.h)
  list(APPEND private_sources ${c}.cxx)
endforeach()
vtk_module_add_module(MIMesh::FiltersCore CLASSES ${classes} HEADERS vtkMIMeshRefusal.h
  PRIVATE_HEADERS ${private_headers} SOURCES ${private_sources})
# Eigen and CGAL stay private to this module; CGAL's exact predicates need -frounding-math.
vtk_module_link(MIMesh::FiltersCore PRIVATE Eigen3::Eigen CGAL::CGAL)
set(cgal_sources vtkMIMeshExactGeodesic.cxx vtkMIMeshSelfIntersections.cxx
  vtkMIMeshSurfaceDistance.cxx)
set_source_files_properties(${cgal_sources} PROPERTIES COMPILE_OPTIONS -frounding-math)
# CGAL::CGAL's usage requirements give -frounding-math to every source of the module, which
# makes GCC treat each floating-point operation as depending on the rounding mode: no
# vectorized sqrt, less folding, in the tracer's and Eigen's inner loops. The sources that do
# not include CGAL are compiled with GCC's defaults instead, and without errno from math
# functions (nothing reads it), which is what lets a loop of sqrt vectorize.
foreach(c IN LISTS classes private_classes)
  if(NOT "${c}.cxx" IN_LIST cgal_sources)
    set_source_files_properties(${c}.cxx PROPERTIES COMPILE_OPTIONS "-fno-rounding-math;-fno-math-errno")
  endif()
endforeach()
