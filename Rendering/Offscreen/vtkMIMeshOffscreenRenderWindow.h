/**
 * @class   vtkMIMeshOffscreenRenderWindow
 * @brief   a render window that draws through OSMesa, with no X display
 *
 * Debian's VTK 9.1 is built for GLX only and has no OSMesa window. This class is a
 * vtkGenericOpenGLRenderWindow that creates its own OSMesa context (RGBA, 24 depth bits,
 * core profile 3.2) on a client-side pixel buffer, keeps it current, and resizes the buffer
 * with the window. Read the image back with vtkWindowToImageFilter as usual.
 *
 * Two conditions make it work (see the README's section "Offscreen rendering"):
 * 1. libOSMesa must answer the gl* calls before GLVND's libGL/libOpenGL, and GLEW's
 *    glXGetProcAddress* queries must reach OSMesa: executables link the mimesh_glshim
 *    library and libOSMesa first (CMake: mimesh_link_offscreen), and the Python package
 *    `mimesh` loads both with RTLD_GLOBAL before VTK's OpenGL module.
 * 2. GLEW's GLX half then fails harmlessly ("GLEW could not be initialized: Unknown
 *    error"); that message is recognised and not shown. If GL calls reach GLVND instead of
 *    OSMesa (VTK's OpenGL module was loaded first), rendering fails with one error saying
 *    so and how to fix it, rather than producing a black image.
 *
 * The window never maps anything on screen; OffScreenRendering is on.
 *
 * @sa vtkMIMeshRenderImage vtkMIMeshChartImage
 */
#ifndef vtkMIMeshOffscreenRenderWindow_h
#define vtkMIMeshOffscreenRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "MIMeshRenderingOffscreenModule.h" // for export macro

#include <string> // for std::string

class vtkImageData;
class vtkRenderer;

class MIMESHRENDERINGOFFSCREEN_EXPORT vtkMIMeshOffscreenRenderWindow
  : public vtkGenericOpenGLRenderWindow
{
public:
  /// Size 300 x 300 (VTK's default), no context until the first render.
  static vtkMIMeshOffscreenRenderWindow* New();
  vtkTypeMacro(vtkMIMeshOffscreenRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Creates the OSMesa context (once) and makes it current.
  void Initialize() override;
  void Finalize() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  void Frame() override;
  void Render() override;
  void SetSize(int width, int height) override;
  void SetSize(int a[2]) override { this->SetSize(a[0], a[1]); }
  int SupportsOpenGL() override { return 1; }
  vtkTypeBool IsDirect() override { return 1; }
  void* GetGenericContext() override { return this->Context; }

  /// True when the last render failed (no OSMesa context, or GL bound to the wrong library).
  bool GetRenderFailed() const { return !this->LastError.empty(); }
  /// Why the last render failed, or empty.
  std::string GetLastError() const { return this->LastError; }
  /// The GL_RENDERER string of the context ("llvmpipe (LLVM 15.0.6, 256 bits)"), once rendered.
  std::string GetRendererString() const { return this->RendererString; }

  /// Renders `renderer` alone at width x height and copies the RGB pixels into `image`; the
  /// renderer is removed again. False (GetLastError says why) when rendering failed.
  bool RenderImage(vtkRenderer* renderer, int width, int height, vtkImageData* image);

protected:
  vtkMIMeshOffscreenRenderWindow();
  ~vtkMIMeshOffscreenRenderWindow() override;

  bool CreateContext();
  void DestroyContext();
  void OnError(const char* message);

  void* Context; // OSMesaContext
  unsigned char* Buffer;
  int BufferSize[2];
  std::string LastError;
  std::string RendererString;

private:
  vtkMIMeshOffscreenRenderWindow(const vtkMIMeshOffscreenRenderWindow&) = delete;
  void operator=(const vtkMIMeshOffscreenRenderWindow&) = delete;
};

#endif
