# Benchmarks print their numbers (medians, with a peer measured in the same run); they are
# built with the project but not run by ctest: `build/bin/mimesh_benchmark_partition`,
# `build/bin/mimesh_benchmark_fit`, `build/bin/mimesh_benchmark_foldovers`,
# `build/bin/mimesh_benchmark_parameterize`, `build/bin/mimesh_benchmark_local_fit`,
# `build/bin/mimesh_benchmark_interpolate`, `build/bin/mimesh_benchmark_export`,
# `build/bin/mimesh_benchmark_normal_maps`, `build/bin/mimesh_benchmark_base`,
# `build/bin/mimesh_benchmark_landmarks`, `build/bin/mimesh_benchmark_scale`
# (Testing/Benchmarks/README.md).
add_executable(mimesh_benchmark_partition BenchmarkPartition.cxx)
target_link_libraries(mimesh_benchmark_partition PRIVATE MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore
  VTK::FiltersModeling VTK::CommonCore CGAL::CGAL Eigen3::Eigen mimesh_warnings)
# CGAL's parameterizers solve with Eigen when told it is there.
target_compile_definitions(mimesh_benchmark_partition PRIVATE CGAL_EIGEN3_ENABLED)
target_compile_options(mimesh_benchmark_partition PRIVATE -frounding-math)
target_compile_definitions(mimesh_benchmark_partition PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_fit BenchmarkFit.cxx)
target_link_libraries(mimesh_benchmark_fit PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersPipeline MIMesh::IOCore
  MIMesh::FiltersCore VTK::CommonCore VTK::FiltersGeneral mimesh_warnings)
target_compile_definitions(mimesh_benchmark_fit PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_foldovers BenchmarkFoldOvers.cxx)
target_link_libraries(mimesh_benchmark_foldovers PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersPipeline
  MIMesh::FiltersSynthetic MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore VTK::CommonMath
  nlohmann_json::nlohmann_json mimesh_warnings)
target_compile_definitions(mimesh_benchmark_foldovers PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")
# The known map of the synthetic pairs, as TestGroundTruth measures it (GroundTruthSupport.h).
target_include_directories(mimesh_benchmark_foldovers PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")

add_executable(mimesh_benchmark_parameterize BenchmarkParameterize.cxx)
target_link_libraries(mimesh_benchmark_parameterize PRIVATE mimesh_parameterize_fixture
  Eigen3::Eigen mimesh_warnings)
# The multigrid preconditioner is private to MIMesh::FiltersCore: read from its source directory.
target_include_directories(mimesh_benchmark_parameterize PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core"
  "${PROJECT_SOURCE_DIR}/Testing/Cxx")

add_executable(mimesh_benchmark_local_fit BenchmarkLocalFit.cxx)
target_link_libraries(mimesh_benchmark_local_fit PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersPipeline
  MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore VTK::FiltersCore mimesh_warnings)
target_compile_definitions(mimesh_benchmark_local_fit PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_interpolate BenchmarkInterpolate.cxx)
target_link_libraries(mimesh_benchmark_interpolate PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersPipeline
  MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore mimesh_warnings)
target_compile_definitions(mimesh_benchmark_interpolate PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_export BenchmarkExport.cxx)
target_link_libraries(mimesh_benchmark_export PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersPipeline
  MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore mimesh_warnings)
target_compile_definitions(mimesh_benchmark_export PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_normal_maps BenchmarkNormalMaps.cxx)
mimesh_link_offscreen(mimesh_benchmark_normal_maps)
target_link_libraries(mimesh_benchmark_normal_maps PRIVATE MIMesh::RenderingOffscreen MIMesh::FiltersHierarchy
  MIMesh::FiltersPipeline MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore VTK::RenderingOpenGL2
  VTK::InteractionStyle mimesh_warnings)
vtk_module_autoinit(TARGETS mimesh_benchmark_normal_maps MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_compile_definitions(mimesh_benchmark_normal_maps PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")

add_executable(mimesh_benchmark_base BenchmarkBaseMesh.cxx)
target_link_libraries(mimesh_benchmark_base PRIVATE MIMesh::FiltersHierarchy MIMesh::FiltersSynthetic
  MIMesh::IOCore MIMesh::FiltersCore VTK::CommonCore VTK::CommonDataModel nlohmann_json::nlohmann_json
  mimesh_warnings)
target_compile_definitions(mimesh_benchmark_base PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")
target_include_directories(mimesh_benchmark_base PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")

add_executable(mimesh_benchmark_landmarks BenchmarkLandmarks.cxx)
target_link_libraries(mimesh_benchmark_landmarks PRIVATE MIMesh::FiltersSynthetic MIMesh::IOCore
  MIMesh::FiltersCore VTK::CommonCore VTK::CommonDataModel nlohmann_json::nlohmann_json
  mimesh_warnings)
target_compile_definitions(mimesh_benchmark_landmarks PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}")
target_include_directories(mimesh_benchmark_landmarks PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")

add_executable(mimesh_benchmark_scale BenchmarkScale.cxx)
mimesh_link_offscreen(mimesh_benchmark_scale)
target_link_libraries(mimesh_benchmark_scale PRIVATE MIMesh::RenderingOffscreen MIMesh::IOCore
  MIMesh::FiltersCore VTK::CommonCore VTK::CommonDataModel VTK::FiltersModeling VTK::RenderingOpenGL2
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
  nlohmann_json::nlohmann_json mimesh_warnings)
vtk_module_autoinit(TARGETS mimesh_benchmark_scale MODULES VTK::RenderingOpenGL2
  VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)
target_compile_definitions(mimesh_benchmark_scale PRIVATE MIMESH_MESH_DIR="${MIMESH_MESH_DIR}"
  MIMESH_DATA_DIR="${PROJECT_SOURCE_DIR}/Data" MIMESH_CLI="$<TARGET_FILE:mimesh>")
add_dependencies(mimesh_benchmark_scale mimesh)
