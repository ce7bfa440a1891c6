set(classes
  vtkMIMeshArrayNames
  vtkMIMeshBaseTopology
  vtkMIMeshCheck
  vtkMIMeshExactGeodesic
  vtkMIMeshMessage
  vtkMIMeshParameterize
  vtkMIMeshPatchLayout
  vtkMIMeshPatchPartition
  vtkMIMeshProposeBaseMesh
  vtkMIMeshSurfaceDistance
  vtkMIMeshUntangleBaseMesh)
# Private helpers (not wrapped, not installed): one topic a file pair.
set(private_sources vtkMIMeshRingWeights.cxx)
vtk_module_add_module(MIMesh::FiltersCore CLASSES ${classes} HEADERS vtkMIMeshRefusal.h
  PRIVATE_HEADERS vtkMIMeshRingWeights.h vtkMIMeshVectorMath.h
  SOURCES ${private_sources})
# Eigen and CGAL stay private to this module; CGAL's exact predicates need -frounding-math.
vtk_module_link(MIMesh::FiltersCore PRIVATE Eigen3::Eigen CGAL::CGAL)
set(cgal_sources vtkMIMeshExactGeodesic.cxx vtkMIMeshSurfaceDistance.cxx)
set_source_files_properties(${cgal_sources} PROPERTIES COMPILE_OPTIONS -frounding-math)
# CGAL::CGAL's usage requirements give -frounding-math to every source of the module, which
# makes GCC treat each floating-point operation as depending on the rounding mode: no
# vectorized sqrt, less folding, in the tracer's and Eigen's inner loops. The sources that do
# not include CGAL are compiled with GCC's defaults instead, and without errno from math
# functions (nothing reads it), which is what lets a loop of sqrt vectorize.
list(TRANSFORM classes APPEND .cxx OUTPUT_VARIABLE class_sources)
foreach(c IN LISTS class_sources private_sources)
  if(NOT "${c}" IN_LIST cgal_sources)
    set_source_files_properties(${c} PROPERTIES COMPILE_OPTIONS "-fno-rounding-math;-fno-math-errno")
  endif()
endforeach()
