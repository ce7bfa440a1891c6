# Extracts the meshes named in shared/notes/data.md from libcgal-demo's data archive into
# ${MIMESH_MESH_DIR}. No input mesh is committed to this repository.
set(MIMESH_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "libcgal-demo's data archive (Debian package libcgal-demo)")
set(MIMESH_MESH_DIR "${CMAKE_BINARY_DIR}/Data/meshes")
set(MIMESH_MESHES
  cow bull triceratops homer hand cactus   # closed genus-0 inputs
  elephant elk mushroom pig)               # refused: genus 3, genus 1, open, several loops
if(NOT EXISTS "${MIMESH_CGAL_DATA_ARCHIVE}")
  message(FATAL_ERROR "${MIMESH_CGAL_DATA_ARCHIVE} not found: install the Debian package "
    "libcgal-demo (the README's first command does).")
endif()
# Extracts the archive's files `paths` (as the archive names them, data/...) that are not yet
# in `destination` into it, each under its own file name.
function(mimesh_extract_from_archive destination)
  set(_missing "")
  foreach(f IN LISTS ARGN)
    get_filename_component(_name "${f}" NAME)
    if(NOT EXISTS "${destination}/${_name}")
      list(APPEND _missing "${f}")
    endif()
  endforeach()
  if(NOT _missing)
    return()
  endif()
  set(_tmp "${CMAKE_BINARY_DIR}/Data/extract.tmp")
  file(REMOVE_RECURSE "${_tmp}")
  file(ARCHIVE_EXTRACT INPUT "${MIMESH_CGAL_DATA_ARCHIVE}" DESTINATION "${_tmp}"
    PATTERNS ${_missing})
  file(MAKE_DIRECTORY "${destination}")
  foreach(f IN LISTS _missing)
    if(NOT EXISTS "${_tmp}/${f}")
      message(FATAL_ERROR "${MIMESH_CGAL_DATA_ARCHIVE} has no ${f}")
    endif()
    get_filename_component(_name "${f}" NAME)
    file(RENAME "${_tmp}/${f}" "${destination}/${_name}")
  endforeach()
  file(REMOVE_RECURSE "${_tmp}")
  message(STATUS "Extracted ${_missing} into ${destination}")
endfunction()

set(_paths "")
foreach(m IN LISTS MIMESH_MESHES)
  list(APPEND _paths "data/meshes/${m}.off")
endforeach()
mimesh_extract_from_archive("${MIMESH_MESH_DIR}" ${_paths})

# Base-mesh files authored here name their inputs as meshes/NAME.off, relative to the file:
# copies beside the extracted meshes make them usable as they are.
file(GLOB MIMESH_BASE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/*.json")
foreach(f IN LISTS MIMESH_BASE_FILES)
  get_filename_component(_name "${f}" NAME)
  configure_file("${f}" "${CMAKE_BINARY_DIR}/Data/${_name}" COPYONLY)
endforeach()

# The archive's PLY files (meshes and point clouds, ascii and binary) for the test that reads
# each with our PLY parser and with VTK's vtkPLYReader and compares (TestOwnMeshReaders).
set(MIMESH_PLY_DIR "${CMAKE_BINARY_DIR}/Data/ply")
mimesh_extract_from_archive("${MIMESH_PLY_DIR}"
  data/meshes/b9.ply data/meshes/colored_tetra.ply data/meshes/sphere.ply
  data/points_3/b9_training.ply data/points_3/ball.ply data/points_3/building.ply
  data/points_3/circles.ply data/points_3/colors.ply data/points_3/example.ply
  data/points_3/hippo1.ply data/points_3/hippo2.ply data/points_3/oni.ply
  data/points_3/spheres.ply)
