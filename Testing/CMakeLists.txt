# Every test is registered in ctest here (not in the modules' own Testing/ folders, which
# vtk_module_build could skip silently). C++: GoogleTest, one ctest entry per test case.
# Python: pytest, one ctest entry per test file, run with DISPLAY unset.
find_package(GTest REQUIRED)
include(GoogleTest)

set(MIMESH_TEST_OUTPUT "${CMAKE_BINARY_DIR}/Testing/Output")
file(MAKE_DIRECTORY "${MIMESH_TEST_OUTPUT}")

add_library(mimesh_test_support STATIC Cxx/TestSupport.cxx Cxx/TestMain.cxx)
target_include_directories(mimesh_test_support PUBLIC Cxx)
target_link_libraries(mimesh_test_support PUBLIC GTest::gtest VTK::CommonCore VTK::CommonDataModel
  MIMesh::FiltersCore
  PRIVATE mimesh_warnings)
target_compile_definitions(mimesh_test_support PUBLIC
  MIMESH_MESH_DIR="${MIMESH_MESH_DIR}"
  MIMESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/Data"
  MIMESH_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  MIMESH_TEST_OUTPUT="${MIMESH_TEST_OUTPUT}")

function(mimesh_add_gtest name)
  cmake_parse_arguments(arg "OFFSCREEN" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  if(arg_OFFSCREEN)
    mimesh_link_offscreen(${name})
  endif()
  target_link_libraries(${name} PRIVATE mimesh_test_support ${arg_LIBRARIES} mimesh_warnings)
  if(arg_OFFSCREEN)
    vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_PREFIX "cxx." PROPERTIES LABELS cxx)
endfunction()

mimesh_add_gtest(TestMeshReaders SOURCES Cxx/TestMeshReaders.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)
# Our own OBJ and PLY parsers (private to MIMesh::IOCore, headers read from its source
# directory) against VTK's readers, and every fuzz reproducer replayed through the mesh gate.
mimesh_add_gtest(TestOwnMeshReaders SOURCES Cxx/TestOwnMeshReaders.cxx
  LIBRARIES MIMesh::IOCore MIMesh::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)
target_include_directories(TestOwnMeshReaders PRIVATE "${PROJECT_SOURCE_DIR}/IO/Core")
target_compile_definitions(TestOwnMeshReaders PRIVATE MIMESH_PLY_DIR="${MIMESH_PLY_DIR}"
  MIMESH_FUZZ_REPRODUCERS="${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/reproducers")
mimesh_add_gtest(TestMeshCheck SOURCES Cxx/TestMeshCheck.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestBaseMesh SOURCES Cxx/TestBaseMesh.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestLandmarks SOURCES Cxx/TestLandmarks.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestCompleteBaseMesh SOURCES Cxx/TestCompleteBaseMesh.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestCheckLandmarks SOURCES Cxx/TestCheckLandmarks.cxx
  LIBRARIES MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestSuggestLandmarks SOURCES Cxx/TestSuggestLandmarks.cxx
  LIBRARIES MIMesh::IOCore MIMesh::FiltersCore MIMesh::FiltersSynthetic VTK::FiltersCore
  VTK::FiltersGeneral VTK::CommonTransforms nlohmann_json::nlohmann_json)
# The octahedron fixtures of the parameterization's suites and benchmark.
add_library(mimesh_parameterize_fixture STATIC Cxx/TestParameterizeFixture.cxx)
target_link_libraries(mimesh_parameterize_fixture PUBLIC mimesh_test_support MIMesh::FiltersCore
  PRIVATE mimesh_warnings)
mimesh_add_gtest(TestParameterize SOURCES Cxx/TestParameterize.cxx
  LIBRARIES mimesh_parameterize_fixture)
mimesh_add_gtest(TestParameterizeRefusals SOURCES Cxx/TestParameterizeRefusals.cxx
  LIBRARIES mimesh_parameterize_fixture)
mimesh_add_gtest(TestSyntheticPair SOURCES Cxx/TestSyntheticPair.cxx
  LIBRARIES MIMesh::FiltersSynthetic MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore nlohmann_json::nlohmann_json)
mimesh_add_gtest(TestRendering OFFSCREEN SOURCES Cxx/TestRendering.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore MIMesh::RenderingOffscreen VTK::RenderingOpenGL2
  VTK::InteractionStyle VTK::IOImage VTK::FiltersCore VTK::FiltersExtraction)

mimesh_add_gtest(TestPatchPartition SOURCES Cxx/TestPatchPartition.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestPatchLayout SOURCES Cxx/TestPatchLayout.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore)
# The helpers of the suites that fit a MIMesh through the one pipeline (TestFitSupport.h).
add_library(mimesh_fit_test_support STATIC Cxx/TestFitSupport.cxx)
target_link_libraries(mimesh_fit_test_support PUBLIC mimesh_test_support MIMesh::FiltersPipeline
  MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore VTK::CommonDataModel
  PRIVATE mimesh_warnings)
foreach(t IN ITEMS TestHierarchy TestFit TestExtractLevel TestBlend TestPipeline TestDetails TestInterpolate TestNormalMap TestCorrespondence)
  mimesh_add_gtest(${t} SOURCES Cxx/${t}.cxx LIBRARIES mimesh_fit_test_support)
endforeach()
target_link_libraries(TestPipeline PRIVATE VTK::CommonTransforms VTK::FiltersGeneral VTK::IOXML
  nlohmann_json::nlohmann_json)
target_link_libraries(TestNormalMap PRIVATE VTK::FiltersCore)
mimesh_add_gtest(TestNormalMapRendering OFFSCREEN SOURCES Cxx/TestNormalMapRendering.cxx
  LIBRARIES mimesh_fit_test_support MIMesh::RenderingOffscreen VTK::RenderingOpenGL2
  VTK::InteractionStyle)
# The partition's tracer and straightener are private to MIMesh::FiltersCore: this test alone
# reads their headers from the module's source directory.
mimesh_add_gtest(TestCurveTracer SOURCES Cxx/TestCurveTracer.cxx LIBRARIES MIMesh::FiltersCore)
target_include_directories(TestCurveTracer PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
# So does the parameterization's multigrid preconditioner.
mimesh_add_gtest(TestMultigrid SOURCES Cxx/TestMultigrid.cxx
  LIBRARIES MIMesh::FiltersCore Eigen3::Eigen)
target_include_directories(TestMultigrid PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
mimesh_add_gtest(TestLocalFit SOURCES Cxx/TestLocalFit.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore)
# The local fit's private helpers (vtkMIMeshLocalFit.h) are tested directly.
target_include_directories(TestLocalFit PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Hierarchy")
mimesh_add_gtest(TestGroundTruth SOURCES Cxx/TestGroundTruth.cxx
  LIBRARIES MIMesh::FiltersHierarchy MIMesh::FiltersSynthetic MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore
  nlohmann_json::nlohmann_json VTK::CommonMath)
mimesh_add_gtest(TestPathFile SOURCES Cxx/TestPathFile.cxx
  LIBRARIES MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestHierarchyFile SOURCES Cxx/TestHierarchyFile.cxx
  LIBRARIES MIMesh::FiltersHierarchy MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore)
mimesh_add_gtest(TestImageFiles SOURCES Cxx/TestImageFiles.cxx
  LIBRARIES MIMesh::IOCore MIMesh::FiltersCore VTK::CommonDataModel VTK::IOImage)
mimesh_add_gtest(TestSurfaceDistance SOURCES Cxx/TestSurfaceDistance.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersSources VTK::CommonTransforms)
mimesh_add_gtest(TestSelfIntersections SOURCES Cxx/TestSelfIntersections.cxx
  LIBRARIES MIMesh::IOCore MIMesh::FiltersCore VTK::FiltersSources)
mimesh_add_gtest(TestErrorTable SOURCES Cxx/TestErrorTable.cxx
  LIBRARIES MIMesh::FiltersPipeline MIMesh::FiltersHierarchy MIMesh::IOCore MIMesh::FiltersCore VTK::CommonDataModel)
# glTF export: read back through VTK's reader, and every file it writes checked by the Khronos
# validator (node, and the validator .ci/build.sh installs into build/tools).
mimesh_add_gtest(TestGLTFExport SOURCES Cxx/TestGLTFExport.cxx
  LIBRARIES mimesh_fit_test_support MIMesh::IOCore VTK::IOGeometry nlohmann_json::nlohmann_json)
target_compile_definitions(TestGLTFExport PRIVATE
  MIMESH_NODE_MODULES="${CMAKE_BINARY_DIR}/tools/node_modules"
  MIMESH_VALIDATE_GLTF="${CMAKE_CURRENT_SOURCE_DIR}/Scripts/validate_gltf.js")

# Python suites: one ctest entry per file; pytest's own summary appears in the log.
file(GLOB mimesh_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_*.py")
foreach(t IN LISTS mimesh_python_tests)
  get_filename_component(n "${t}" NAME_WE)
  add_test(NAME python.${n}
    COMMAND env -u DISPLAY
      "PYTHONPATH=${MIMESH_PYTHONPATH}"
      "MIMESH_BUILD_DIR=${CMAKE_BINARY_DIR}"
      "MIMESH_MESH_DIR=${MIMESH_MESH_DIR}"
      "MIMESH_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/Data"
      "MIMESH_TEST_OUTPUT=${MIMESH_TEST_OUTPUT}"
      /usr/bin/python3 -m pytest -q -p no:cacheprovider "${t}")
  set_tests_properties(python.${n} PROPERTIES LABELS python)
endforeach()

add_subdirectory(Benchmarks)
