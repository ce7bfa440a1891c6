#include "vtkMIMeshRenderImage.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshRefusal.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkMIMeshRenderImage);

namespace
{
// One colour per patch: hues a golden angle apart, so that neighbouring ids differ.
vtkSmartPointer<vtkUnsignedCharArray> PatchColors(vtkIdTypeArray* patches)
{
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(patches->GetNumberOfTuples());
  for (vtkIdType c = 0; c < patches->GetNumberOfTuples(); ++c)
  {
    const double h = std::fmod(0.618033988749895 * double(patches->GetValue(c)), 1.0) * 6.0;
    const double s = 0.55, v = 0.95;
    const int i = static_cast<int>(h) % 6;
    const double f = h - std::floor(h);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    const double rgb[6][3] = { { v, t, p }, { q, v, p }, { p, v, t }, { p, q, v }, { t, p, v },
      { v, p, q } };
    for (int k = 0; k < 3; ++k)
    {
      colors->SetTypedComponent(c, k, static_cast<unsigned char>(255.0 * rgb[i][k]));
    }
  }
  return colors;
}

// Red on the faces `folded` marks (non-zero), `color` on the others.
vtkSmartPointer<vtkUnsignedCharArray> FoldColors(vtkDataArray* folded, const double color[3])
{
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(folded->GetNumberOfTuples());
  const double red[3] = { 0.9, 0.05, 0.05 };
  for (vtkIdType c = 0; c < folded->GetNumberOfTuples(); ++c)
  {
    const double* rgb = folded->GetTuple1(c) != 0.0 ? red : color;
    for (int k = 0; k < 3; ++k)
    {
      colors->SetTypedComponent(c, k, static_cast<unsigned char>(255.0 * rgb[k]));
    }
  }
  return colors;
}

// Draws `actor` with the object-space normal map `map` (vtkMIMeshNormalMapBake's encoding),
// looked up at the points' texture coordinates: each fragment's normal is the map's, taken
// into view coordinates by the mapper's own normal matrix (normalMatrix, which the fragment
// shader of a mapper with normals declares), instead of the interpolated vertex
// normal; the map does not tint the colour.
void UseNormalMap(vtkActor* actor, vtkImageData* map)
{
  vtkNew<vtkTexture> texture;
  texture->SetInputData(map);
  texture->InterpolateOn();
  texture->EdgeClampOn();
  texture->RepeatOff();
  actor->GetProperty()->SetTexture("mimeshNormalMap", texture);
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  shaders->AddFragmentShaderReplacement("//VTK::Normal::Impl", false,
    "//VTK::Normal::Impl\n"
    "  normalVCVSOutput = normalize(normalMatrix *\n"
    "    (texture(mimeshNormalMap, tcoordVCVSOutput).rgb * 2.0 - 1.0));\n"
    "  if (gl_FrontFacing == false) { normalVCVSOutput = -normalVCVSOutput; }\n",
    false);
  shaders->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true, "", false);
}
} // namespace

//------------------------------------------------------------------------------
vtkMIMeshRenderImage::vtkMIMeshRenderImage()
  : Width(800)
  , Height(600)
  , Azimuth(30.0)
  , Elevation(15.0)
  , Color{ 0.82, 0.72, 0.58 }
  , Background{ 1.0, 1.0, 1.0 }
  , LineWidth(3.0)
  , FrameBounds{ 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 }
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkMIMeshRenderImage::~vtkMIMeshRenderImage() = default;

int vtkMIMeshRenderImage::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vtkMIMeshOffscreenRenderWindow* vtkMIMeshRenderImage::GetRenderWindow()
{
  if (!this->Window)
  {
    this->Window = vtkSmartPointer<vtkMIMeshOffscreenRenderWindow>::New();
  }
  return this->Window;
}

//------------------------------------------------------------------------------
int vtkMIMeshRenderImage::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkMIMeshRenderImage::RequestUpdateExtent(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  // Without this the pipeline asks the maps for the picture's extent (an error where the
  // picture is larger than a map).
  for (int i = 0; i < inputVector[1]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = inputVector[1]->GetInformationObject(i);
    if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

int vtkMIMeshRenderImage::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int n = inputVector[0]->GetNumberOfInformationObjects();
  if (n == 0)
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, "No input to render.");
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(this->Background);
  for (int i = 0; i < n; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      continue;
    }
    vtkNew<vtkPolyData> copy; // the mapper must not hold on to the pipeline's data
    copy->ShallowCopy(input);
    if (copy->GetNumberOfPolys() > 0 && !copy->GetPointData()->GetNormals())
    {
      // Smooth shading; no splitting, so points stay as they are.
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(copy);
      normals->SplittingOff();
      normals->ConsistencyOff();
      normals->Update();
      copy->ShallowCopy(normals->GetOutput());
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(copy);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkImageData* map = i < inputVector[1]->GetNumberOfInformationObjects()
                          ? vtkImageData::GetData(inputVector[1], i)
                          : nullptr;
    map = map && map->GetNumberOfPoints() > 0 && copy->GetPointData()->GetTCoords() ? map : nullptr;
    vtkDataArray* folded = copy->GetCellData()->GetArray("FoldedFace");
    if (!copy->GetCellData()->GetArray("Colors") && this->ColorByFolds && folded)
    {
      copy->GetCellData()->AddArray(FoldColors(folded, this->Color));
    }
    else if (!copy->GetCellData()->GetArray("Colors") && this->ColorByPatch)
    {
      if (auto* patches = vtkIdTypeArray::SafeDownCast(
            copy->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId())))
      {
        copy->GetCellData()->AddArray(PatchColors(patches));
      }
    }
    auto* pointColors =
      vtkUnsignedCharArray::SafeDownCast(copy->GetPointData()->GetArray("Colors"));
    auto* cellColors = vtkUnsignedCharArray::SafeDownCast(copy->GetCellData()->GetArray("Colors"));
    if (pointColors || cellColors)
    {
      mapper->ScalarVisibilityOn();
      mapper->SetColorModeToDirectScalars();
      mapper->SetScalarModeToUsePointFieldData();
      if (!pointColors)
      {
        mapper->SetScalarModeToUseCellFieldData();
      }
      mapper->SelectColorArray("Colors");
    }
    else
    {
      mapper->ScalarVisibilityOff();
    }
    const bool linesOnly = copy->GetNumberOfPolys() + copy->GetNumberOfStrips() == 0;
    vtkProperty* property = actor->GetProperty();
    if (linesOnly)
    {
      property->SetColor(0.1, 0.1, 0.1);
      property->SetLineWidth(this->LineWidth);
      property->LightingOff();
    }
    else
    {
      property->SetColor(this->Color);
      property->SetSpecular(0.2);
      property->SetEdgeVisibility(this->EdgeVisibility);
      property->SetEdgeColor(0.15, 0.15, 0.15);
      property->SetSpecularPower(20.0);
    }
    vtkDataArray* tcoords = copy->GetPointData()->GetTCoords();
    const bool atlas = tcoords && tcoords->GetName() &&
                       std::string(tcoords->GetName()) == vtkMIMeshArrayNames::AtlasCoordinates();
    if (map && !linesOnly)
    {
      UseNormalMap(actor, map);
    }
    else if (tcoords && !atlas && !linesOnly)
    {
      // A checkerboard, one square per unit of texture coordinate (see
      // vtkMIMeshParameterCheckerboard).
      vtkNew<vtkImageData> checker;
      checker->SetDimensions(2, 2, 1);
      checker->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
      auto* px = static_cast<unsigned char*>(checker->GetScalarPointer());
      const unsigned char dark = 30, light = 240;
      const unsigned char values[4] = { dark, light, light, dark };
      for (int i = 0; i < 4; ++i)
      {
        px[3 * i] = px[3 * i + 1] = px[3 * i + 2] = values[i];
      }
      vtkNew<vtkTexture> texture;
      texture->SetInputData(checker);
      texture->InterpolateOff();
      texture->RepeatOn();
      actor->SetTexture(texture);
      property->SetColor(1.0, 1.0, 1.0);
      // Texture coordinates scaled so that one texel spans one unit: the 2x2 image repeats
      // every 2 units, each texel one square.
      vtkNew<vtkTransform> scale;
      scale->Scale(0.5, 0.5, 1.0);
      texture->SetTransform(scale);
    }
    renderer->AddActor(actor);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  {
    // Looking from the axis most nearly perpendicular to ViewUp (VTK's default camera, from +z,
    // for the default ViewUp), made perpendicular.
    const double* up = this->ViewUp;
    const double norm = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    if (!(norm > 1e-12) || !std::isfinite(norm))
    {
      return vtkMIMeshRefusal::Refuse(this, this->LastError, output,
        "the view-up vector (" + std::to_string(up[0]) + ", " + std::to_string(up[1]) + ", " +
          std::to_string(up[2]) + ") has no direction");
    }
    const double u[3] = { up[0] / norm, up[1] / norm, up[2] / norm };
    const double axes[3][3] = { { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 } };
    int best = 0;
    for (int a = 1; a < 3; ++a)
    {
      const double da = std::abs(u[0] * axes[a][0] + u[1] * axes[a][1] + u[2] * axes[a][2]);
      const double db =
        std::abs(u[0] * axes[best][0] + u[1] * axes[best][1] + u[2] * axes[best][2]);
      best = da < db ? a : best;
    }
    const double* c = axes[best];
    const double d = u[0] * c[0] + u[1] * c[1] + u[2] * c[2];
    double from[3] = { c[0] - d * u[0], c[1] - d * u[1], c[2] - d * u[2] };
    const double length = std::sqrt(from[0] * from[0] + from[1] * from[1] + from[2] * from[2]);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(from[0] / length, from[1] / length, from[2] / length);
    camera->SetViewUp(u);
  }
  const bool framed = this->FrameBounds[0] <= this->FrameBounds[1];
  auto reset = [&]()
  {
    if (framed)
    {
      renderer->ResetCamera(this->FrameBounds);
    }
    else
    {
      renderer->ResetCamera();
    }
  };
  reset();
  camera->Azimuth(this->Azimuth);
  camera->Elevation(this->Elevation);
  camera->OrthogonalizeViewUp();
  reset();
  camera->Zoom(1.3); // ResetCamera frames the bounding sphere, which leaves wide margins
  renderer->ResetCameraClippingRange();

  vtkMIMeshOffscreenRenderWindow* window = this->GetRenderWindow();
  if (!window->RenderImage(renderer, this->Width, this->Height, output))
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, window->GetLastError());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMIMeshRenderImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << " x " << this->Height << "\n";
  os << indent << "Azimuth, Elevation: " << this->Azimuth << ", " << this->Elevation << "\n";
  os << indent << "ViewUp: " << this->ViewUp[0] << ", " << this->ViewUp[1] << ", "
     << this->ViewUp[2] << "\n";
  os << indent << "EdgeVisibility: " << this->EdgeVisibility << "\n";
  os << indent << "ColorByPatch, ColorByFolds: " << this->ColorByPatch << ", " << this->ColorByFolds
     << "\n";
}
