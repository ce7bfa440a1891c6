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
set(_missing "")
foreach(m IN LISTS MIMESH_MESHES)
  if(NOT EXISTS "${MIMESH_MESH_DIR}/${m}.off")
    list(APPEND _missing "data/meshes/${m}.off")
  endif()
endforeach()
if(_missing)
  set(_tmp "${CMAKE_BINARY_DIR}/Data/extract.tmp")
  file(REMOVE_RECURSE "${_tmp}")
  file(ARCHIVE_EXTRACT INPUT "${MIMESH_CGAL_DATA_ARCHIVE}" DESTINATION "${_tmp}"
    PATTERNS ${_missing})
  file(MAKE_DIRECTORY "${MIMESH_MESH_DIR}")
  foreach(f IN LISTS _missing)
    if(NOT EXISTS "${_tmp}/${f}")
      message(FATAL_ERROR "${MIMESH_CGAL_DATA_ARCHIVE} has no ${f}")
    endif()
    get_filename_component(_name "${f}" NAME)
    file(RENAME "${_tmp}/${f}" "${MIMESH_MESH_DIR}/${_name}")
  endforeach()
  file(REMOVE_RECURSE "${_tmp}")
  message(STATUS "Extracted ${_missing} into ${MIMESH_MESH_DIR}")
endif()

# Base-mesh files authored here name their inputs as meshes/NAME.off, relative to the file:
# copies beside the extracted meshes make them usable as they are.
file(GLOB MIMESH_BASE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/*.json")
foreach(f IN LISTS MIMESH_BASE_FILES)
  get_filename_component(_name "${f}" NAME)
  configure_file("${f}" "${CMAKE_BINARY_DIR}/Data/${_name}" COPYONLY)
endforeach()
