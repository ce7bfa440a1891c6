set(classes
  vtkMIMeshAtomicFile
  vtkMIMeshOFFReader
  vtkMIMeshReader
  vtkMIMeshBaseMeshReader
  vtkMIMeshBaseMeshWriter
  vtkMIMeshFileWriter
  vtkMIMeshGLTFWriter
  vtkMIMeshHierarchyReader
  vtkMIMeshHierarchyWriter
  vtkMIMeshImageReader
  vtkMIMeshImageWriter
  vtkMIMeshLandmarkReader
  vtkMIMeshPathReader
  vtkMIMeshPathWriter
  vtkMIMeshPNGWriter
  vtkMIMeshPolyDataWriter
  vtkMIMeshStorageTable)
vtk_module_add_module(MIMesh::IOCore CLASSES ${classes}
  NOWRAP_HEADERS vtkMIMeshImageFiles.h
  PRIVATE_HEADERS vtkMIMeshImageFilesTable.h vtkMIMeshHierarchyFormat.h vtkMIMeshHierarchyParser.h vtkMIMeshJSONSupport.h
    vtkMIMeshGLTFModel.h vtkMIMeshMeshParsing.h vtkMIMeshOBJParser.h vtkMIMeshPLYParser.h
    vtkMIMeshVTPCheck.h
  SOURCES vtkMIMeshImageFiles.cxx vtkMIMeshHierarchyParser.cxx vtkMIMeshJSONSupport.cxx vtkMIMeshGLTFModel.cxx
    vtkMIMeshMeshParsing.cxx vtkMIMeshOBJParser.cxx vtkMIMeshPLYParser.cxx
    vtkMIMeshVTPCheck.cxx)
# JSON and tinygltf (Debian's shared library, so that its implementation is not compiled
# here) stay private to this module.
vtk_module_link(MIMesh::IOCore PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
  ${CMAKE_DL_LIBS})

# OpenImageIO (every image file: the normal maps, the pictures, the test baselines) in a
# library of its own beside this module's, which vtkMIMeshImageFiles loads on first use:
# OpenImageIO's 260 shared libraries take 0.4 s to load, which every program and every
# `import mimesh` paid when this module linked it (vtkMIMeshImageFiles.h).
add_library(MIMeshOpenImageIO MODULE OpenImageIO/vtkMIMeshImageFilesOIIO.cxx)
target_include_directories(MIMeshOpenImageIO PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MIMeshOpenImageIO PRIVATE PkgConfig::OIIO mimesh_warnings)
set_target_properties(MIMeshOpenImageIO PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  CXX_VISIBILITY_PRESET hidden)
install(TARGETS MIMeshOpenImageIO LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
# Whatever links this module can load it.
get_target_property(mimesh_iocore_target MIMesh::IOCore ALIASED_TARGET)
add_dependencies(${mimesh_iocore_target} MIMeshOpenImageIO)
