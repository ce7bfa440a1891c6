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
  PRIVATE_HEADERS vtkMIMeshHierarchyFormat.h vtkMIMeshHierarchyParser.h vtkMIMeshJSONSupport.h
    vtkMIMeshGLTFModel.h vtkMIMeshMeshParsing.h vtkMIMeshOBJParser.h vtkMIMeshPLYParser.h
    vtkMIMeshVTPCheck.h
  SOURCES vtkMIMeshHierarchyParser.cxx vtkMIMeshJSONSupport.cxx vtkMIMeshGLTFModel.cxx
    vtkMIMeshMeshParsing.cxx vtkMIMeshOBJParser.cxx vtkMIMeshPLYParser.cxx
    vtkMIMeshVTPCheck.cxx)
# JSON, OpenImageIO (the normal maps' files) and tinygltf (Debian's shared library, so that
# its implementation is not compiled here) stay private to this module.
vtk_module_link(MIMesh::IOCore PRIVATE nlohmann_json::nlohmann_json PkgConfig::OIIO TinyGLTF::TinyGLTF)
