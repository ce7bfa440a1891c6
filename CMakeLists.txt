cmake_minimum_required(VERSION 3.18)
project(MIMesh VERSION 0.1.0 LANGUAGES C CXX)

# Multiresolution interpolation meshes (Michikawa et al. 2001) as VTK modules.
# Layout: Filters/, IO/, Rendering/ hold VTK modules (namespace MIMesh::), Apps/ the
# command line, Testing/ the test suites, Data/ the files this project authors.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(BUILD_SHARED_LIBS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(MIMESH_CCACHE ccache)
if(MIMESH_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${MIMESH_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${MIMESH_CCACHE}")
endif()

# The Python that has vtk (Debian's python3-vtk9 is built for /usr/bin/python3); another
# interpreter may come first on PATH, so it is named explicitly before VTK looks for one.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter that has vtk")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersExtraction
  IOCore IOGeometry IOPLY IOXML IOImage IOLegacy
  RenderingCore RenderingOpenGL2 InteractionStyle ImagingCore
  ChartsCore RenderingContext2D RenderingContextOpenGL2 RenderingFreeType
  Python WrappingPythonCore)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Every image file (IOCore's libMIMeshOpenImageIO, loaded on first use). Through pkg-config:
# Debian's OpenImageIOConfig.cmake names
# the command-line tools (/usr/bin/iconvert...), which libopenimageio-dev does not ship.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
# glTF 2.0 files (IOCore's vtkMIMeshGLTFWriter): Debian's libtinygltf-dev.
find_package(TinyGLTF REQUIRED)
# CGAL's package declares option(BUILD_TESTING ... OFF), which would switch the tests off in
# a fresh build directory: CTest declares it first (ON).
include(CTest)
find_package(CGAL REQUIRED) # remeshing (FiltersSynthetic); tests and benchmarks: oracles

# Warnings apply to this project's own targets only (never pushed onto consumers).
add_library(mimesh_warnings INTERFACE)
target_compile_options(mimesh_warnings INTERFACE -Wall -Wextra)

# Offscreen rendering through OSMesa (see Rendering/Offscreen/README.md): a tiny library
# that answers GLEW's glXGetProcAddress* queries from OSMesa, and a helper that puts it and
# libOSMesa first in an executable's link order so that OSMesa's gl* entry points win.
add_subdirectory(Rendering/Offscreen/GLShim)

# The fuzz build (Testing/Fuzz/README.md; off by default, and then nothing below changes):
# clang 14, ASan + UBSan + libFuzzer's coverage on the project's sources, and only the
# modules the readers need.
option(MIMESH_FUZZ "Build the libFuzzer targets (Testing/Fuzz), instrumented; clang++-14" OFF)
set(mimesh_request_modules MIMesh::FiltersCore MIMesh::FiltersHierarchy MIMesh::FiltersPipeline
  MIMesh::FiltersSynthetic MIMesh::IOCore MIMesh::RenderingOffscreen)
set(mimesh_want_by_default ON)
if(MIMESH_FUZZ)
  include(Testing/Fuzz/FuzzFlags.cmake)
  set(mimesh_request_modules MIMesh::IOCore)
  set(mimesh_want_by_default OFF)
endif()

vtk_module_find_modules(mimesh_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES ${mimesh_module_files}
  REQUEST_MODULES ${mimesh_request_modules}
  PROVIDES_MODULES mimesh_modules
  WANT_BY_DEFAULT ${mimesh_want_by_default}
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${mimesh_modules}
  INSTALL_EXPORT MIMesh
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mimesh"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/mimesh"
  VERSION "${PROJECT_VERSION}")
foreach(m IN LISTS mimesh_modules)
  vtk_module_compile_options(${m} PRIVATE -Wall -Wextra)
endforeach()
if(MIMESH_FUZZ)
  add_subdirectory(Testing/Fuzz)
  return() # no Python, command line, data or test suites in the fuzz build
endif()

# Python: every module wrapped into one package, `mimesh`, beside vtkmodules.
vtk_module_python_default_destination(MIMESH_PYTHON_DESTINATION)
vtk_module_wrap_python(
  MODULES ${mimesh_modules}
  TARGET MIMesh::Python
  PYTHON_PACKAGE mimesh
  MODULE_DESTINATION "${MIMESH_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/mimesh"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
set(MIMESH_PYTHONPATH "${CMAKE_BINARY_DIR}/${MIMESH_PYTHON_DESTINATION}")
configure_file(Rendering/Offscreen/mimesh_init.py.in
  "${MIMESH_PYTHONPATH}/mimesh/__init__.py" @ONLY)

# Input meshes come from Debian's libcgal-demo archive, extracted at configure time.
include(Data/ExtractMeshes.cmake)

add_subdirectory(Apps)

# Synthetic ground-truth pairs, made at build time by a small tool (Data/Synthetic.md).
add_subdirectory(Filters/Synthetic/Tools)
include(Data/SyntheticMeshes.cmake)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
