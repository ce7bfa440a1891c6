set(classes
  vtkMIMeshChartImage
  vtkMIMeshOffscreenRenderWindow
  vtkMIMeshRenderImage
  vtkMIMeshImageCompare
  vtkMIMeshParameterCheckerboard)
vtk_module_add_module(MIMesh::RenderingOffscreen CLASSES ${classes})
# OSMesa stays private to this module; the shim (GLShim/) comes first so that its
# glXGetProcAddress* and OSMesa's gl* win symbol resolution over GLVND's stubs.
# OpenImageIO (the baselines' comparison) comes through MIMesh::IOCore's vtkMIMeshImageFiles.
vtk_module_link(MIMesh::RenderingOffscreen PRIVATE mimesh_glshim PkgConfig::OSMESA)
