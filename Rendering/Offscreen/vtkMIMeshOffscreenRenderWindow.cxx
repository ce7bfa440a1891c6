#include "vtkMIMeshOffscreenRenderWindow.h"

#include "vtk_glew.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkImageData.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkWindowToImageFilter.h"

// vtk_glew.h stands in for GL/gl.h and undefines GLAPI; osmesa.h needs it back.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkMIMeshOffscreenRenderWindow);

namespace
{
const char* const WrongLibrary =
  "OpenGL calls reach GLVND's libGL instead of OSMesa, so nothing can be rendered offscreen. "
  "In Python, import mimesh before any vtkmodules rendering module (or start with "
  "LD_PRELOAD=\"libOSMesa.so.8 <build>/lib/libmimesh_glshim.so\"); in C++, link the "
  "executable with mimesh_link_offscreen() so that libOSMesa comes first.";
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshOffscreenRenderWindow::vtkMIMeshOffscreenRenderWindow()
  : Context(nullptr)
  , Buffer(nullptr)
  , BufferSize{ 0, 0 }
{
  this->SetShowWindow(false);
  this->SetUseOffScreenBuffers(true);
  this->SetOwnContext(false);
  this->SetReadyForRendering(true);
  this->SetMapped(1);
  this->SetIsDirect(1);
  this->SetSupportsOpenGL(1);

  // Errors this window raises (GLEW's among them) pass through OnError first.
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(this);
  onError->SetCallback([](vtkObject*, unsigned long, void* self, void* callData) {
    static_cast<vtkMIMeshOffscreenRenderWindow*>(self)->OnError(
      static_cast<const char*>(callData));
  });
  this->AddObserver(vtkCommand::ErrorEvent, onError);
}

vtkMIMeshOffscreenRenderWindow::~vtkMIMeshOffscreenRenderWindow()
{
  this->Finalize();
  this->DestroyContext();
}

//------------------------------------------------------------------------------
void vtkMIMeshOffscreenRenderWindow::OnError(const char* message)
{
  const std::string text = message ? message : "";
  if (text.find("GLEW could not be initialized: Unknown error") != std::string::npos)
  {
    return; // GLEW's GLX half finds no display; the GL half worked. Not an error.
  }
  if (text.find("GLEW could not be initialized") != std::string::npos)
  {
    this->LastError = WrongLibrary;
    vtkOutputWindowDisplayErrorText((std::string("vtkMIMeshOffscreenRenderWindow: ") +
      this->LastError + "\n").c_str());
    return;
  }
  vtkOutputWindowDisplayErrorText(text.c_str());
}

//------------------------------------------------------------------------------
bool vtkMIMeshOffscreenRenderWindow::CreateContext()
{
  if (this->Context)
  {
    return true;
  }
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
    OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!this->Context)
  {
    this->LastError = "OSMesa could not create an OpenGL 3.2 core context.";
    vtkErrorMacro(<< this->LastError);
    return false;
  }
  return true;
}

void vtkMIMeshOffscreenRenderWindow::DestroyContext()
{
  if (this->Context)
  {
    OSMesaDestroyContext(static_cast<OSMesaContext>(this->Context));
    this->Context = nullptr;
  }
  delete[] this->Buffer;
  this->Buffer = nullptr;
  this->BufferSize[0] = this->BufferSize[1] = 0;
}

//------------------------------------------------------------------------------
void vtkMIMeshOffscreenRenderWindow::MakeCurrent()
{
  if (!this->Context)
  {
    return;
  }
  const int w = std::max(1, this->Size[0]), h = std::max(1, this->Size[1]);
  if (!this->Buffer || this->BufferSize[0] != w || this->BufferSize[1] != h)
  {
    delete[] this->Buffer;
    this->Buffer = new unsigned char[static_cast<size_t>(w) * h * 4];
    this->BufferSize[0] = w;
    this->BufferSize[1] = h;
  }
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(this->Context), this->Buffer,
        GL_UNSIGNED_BYTE, w, h))
  {
    this->LastError = "OSMesa could not make its context current.";
    vtkErrorMacro(<< this->LastError);
    return;
  }
  this->SetIsCurrent(true);
  this->Superclass::MakeCurrent(); // observers of WindowMakeCurrentEvent
}

void vtkMIMeshOffscreenRenderWindow::ReleaseCurrent()
{
  this->SetIsCurrent(false);
}

bool vtkMIMeshOffscreenRenderWindow::IsCurrent()
{
  return this->Context &&
    OSMesaGetCurrentContext() == static_cast<OSMesaContext>(this->Context);
}

//------------------------------------------------------------------------------
void vtkMIMeshOffscreenRenderWindow::Initialize()
{
  if (!this->CreateContext())
  {
    return;
  }
  this->MakeCurrent();
  if (!this->Initialized)
  {
    // GLEW reads the GL version through the same binding as VTK. With GL calls reaching
    // GLVND instead of OSMesa there is none, and VTK's own initialisation would crash.
    const GLenum glew = glewInit();
    if (glew == GLEW_ERROR_NO_GL_VERSION || glew == GLEW_ERROR_GL_VERSION_10_ONLY)
    {
      this->LastError = WrongLibrary;
      vtkErrorMacro(<< this->LastError);
      return;
    }
    this->OpenGLInit();
    const char* renderer = nullptr;
    using GetString = const unsigned char* (*)(unsigned int);
    // Ask OSMesa directly: the answer shows which renderer draws.
    if (auto getString = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString")))
    {
      renderer = reinterpret_cast<const char*>(getString(0x1F01 /* GL_RENDERER */));
    }
    this->RendererString = renderer ? renderer : "";
  }
}

void vtkMIMeshOffscreenRenderWindow::Finalize()
{
  if (this->Context && this->Initialized)
  {
    this->MakeCurrent();
    this->ReleaseGraphicsResources(this);
  }
  this->Initialized = false;
}

void vtkMIMeshOffscreenRenderWindow::Frame()
{
  this->Superclass::Frame();
}

void vtkMIMeshOffscreenRenderWindow::SetSize(int width, int height)
{
  if (this->Size[0] == width && this->Size[1] == height)
  {
    return;
  }
  this->Superclass::SetSize(width, height);
  if (this->Context)
  {
    this->MakeCurrent();
  }
}

//------------------------------------------------------------------------------
void vtkMIMeshOffscreenRenderWindow::Render()
{
  this->LastError.clear();
  this->Initialize();
  if (!this->LastError.empty() || !this->Context)
  {
    return;
  }
  this->Superclass::Render();
}

//------------------------------------------------------------------------------
bool vtkMIMeshOffscreenRenderWindow::RenderImage(
  vtkRenderer* renderer, int width, int height, vtkImageData* image)
{
  this->GetRenderers()->RemoveAllItems();
  this->AddRenderer(renderer);
  this->SetSize(width, height);
  this->Render();
  if (this->GetRenderFailed())
  {
    this->RemoveRenderer(renderer);
    return false;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  image->ShallowCopy(grab->GetOutput());
  this->RemoveRenderer(renderer);
  return true;
}

void vtkMIMeshOffscreenRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
