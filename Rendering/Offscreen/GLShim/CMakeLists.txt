# libmimesh_glshim: GLEW (as Debian builds it) asks glXGetProcAddressARB for every GL entry
# point. With no X display there is no GLX context, so this library answers from OSMesa.
# It must be loaded before libGLX: executables link it first (mimesh_link_offscreen), and
# the Python package preloads it with RTLD_GLOBAL before VTK's OpenGL module is imported.
add_library(mimesh_glshim SHARED mimesh_glshim.c)
target_link_libraries(mimesh_glshim PUBLIC PkgConfig::OSMESA)
target_compile_options(mimesh_glshim PRIVATE -Wall -Wextra)
set_target_properties(mimesh_glshim PROPERTIES C_VISIBILITY_PRESET default)
install(TARGETS mimesh_glshim EXPORT MIMesh LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# Call on every executable that renders offscreen: puts the shim and libOSMesa at the front
# of its link line (and so of its DT_NEEDED list), ahead of VTK and GLVND's libGL/libOpenGL.
# Link options come before the objects and every library on GCC's link line, so the two
# libraries become the executable's first DT_NEEDED entries.
function(mimesh_link_offscreen target)
  target_link_libraries(${target} PRIVATE mimesh_glshim PkgConfig::OSMESA)
  target_link_options(${target} BEFORE PRIVATE "LINKER:--no-as-needed"
    "$<TARGET_FILE:mimesh_glshim>" ${OSMESA_LINK_LIBRARIES})
  add_dependencies(${target} mimesh_glshim)
endfunction()
