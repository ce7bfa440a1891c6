# libFuzzer targets (MIMESH_FUZZ only; Testing/Fuzz/README.md, run by run_fuzzers.sh): one
# executable per reader, linked with libFuzzer's main, into bin/ as fuzz_NAME.
function(mimesh_add_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE MIMesh::IOCore VTK::CommonCore mimesh_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endfunction()

mimesh_add_fuzzer(off FuzzOFFReader.cxx)
foreach(extension obj ply stl vtp)
  mimesh_add_fuzzer(${extension} FuzzMeshReader.cxx)
  target_compile_definitions(fuzz_${extension} PRIVATE MIMESH_FUZZ_EXTENSION="${extension}")
endforeach()
mimesh_add_fuzzer(base FuzzBaseMeshReader.cxx)
mimesh_add_fuzzer(landmarks FuzzLandmarkReader.cxx)
mimesh_add_fuzzer(mimesh FuzzHierarchyReader.cxx)
