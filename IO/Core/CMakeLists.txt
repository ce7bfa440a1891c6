set(classes
  vtkMIMeshAtomicFile
  vtkMIMeshOFFReader
  vtkMIMeshReader
  vtkMIMeshBaseMeshReader
  vtkMIMeshBaseMeshWriter
  vtkMIMeshFileWriter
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
  SOURCES vtkMIMeshHierarchyParser.cxx vtkMIMeshJSONSupport.cxx)
# JSON and OpenImageIO (the normal maps' files) stay private to this module.
vtk_module_link(MIMesh::IOCore PRIVATE nlohmann_json::nlohmann_json PkgConfig::OIIO)
