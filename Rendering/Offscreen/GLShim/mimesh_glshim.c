/* Answers GLX proc-address queries from OSMesa; see CMakeLists.txt beside this file. */
#include <GL/osmesa.h>

typedef void (*mimesh_gl_proc)(void);

mimesh_gl_proc glXGetProcAddressARB(const unsigned char* name)
{
  return (mimesh_gl_proc)OSMesaGetProcAddress((const char*)name);
}

mimesh_gl_proc glXGetProcAddress(const unsigned char* name)
{
  return (mimesh_gl_proc)OSMesaGetProcAddress((const char*)name);
}

/* Lets the Python package and the render window check that this library is loaded. */
int mimesh_glshim_loaded(void)
{
  return 1;
}
