#include "vtkMIMeshRenderImage.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshRefusal.h"
#include "vtkMIMeshTextureAtlas.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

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

// The names of the point arrays that carry each point's chart (UseNormalMap): the corners of
// its base face's triangle in the atlas, as texture coordinates.
const char* const ChartAB = "mimesh.ChartAB";
const char* const ChartC = "mimesh.ChartC";

// Adds to `mesh` (an extracted level with atlas coordinates: its points' base faces and the
// atlas layout, vtkMIMeshExtractLevel's) each point's chart: corners c0 and c1 (ChartAB, four
// components) and c2 (ChartC, two) of its base face's atlas triangle. A point on a base edge
// has a copy per face, so all three corners of a triangle carry the same chart. False, and
// nothing added, for a mesh without them.
bool AddCharts(vtkPolyData* mesh)
{
  auto* face = vtkIdTypeArray::SafeDownCast(
    mesh->GetPointData()->GetAbstractArray(vtkMIMeshArrayNames::BaseFace()));
  auto* layout = vtkIntArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::AtlasLayout()));
  if (!face || !layout || layout->GetNumberOfValues() < 3 ||
      face->GetNumberOfValues() != mesh->GetNumberOfPoints())
  {
    return false;
  }
  vtkNew<vtkMIMeshTextureAtlas> atlas;
  atlas->SetNumberOfFaces(layout->GetValue(0));
  atlas->SetSize(layout->GetValue(1));
  atlas->SetPadding(layout->GetValue(2));
  if (!atlas->Check().empty())
  {
    return false;
  }
  vtkNew<vtkFloatArray> ab, c;
  ab->SetName(ChartAB);
  ab->SetNumberOfComponents(4);
  ab->SetNumberOfTuples(mesh->GetNumberOfPoints());
  c->SetName(ChartC);
  c->SetNumberOfComponents(2);
  c->SetNumberOfTuples(mesh->GetNumberOfPoints());
  const double corners[3][2] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } }; // c0, c1, c2
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    const vtkIdType f = face->GetValue(i);
    double st[3][2] = {};
    for (int j = 0; j < 3 && f >= 0 && f < layout->GetValue(0); ++j)
    {
      atlas->MapToTextureCoordinate(f, corners[j], st[j]);
    }
    for (int j = 0; j < 4; ++j)
    {
      ab->SetTypedComponent(i, j, static_cast<float>(st[j / 2][j % 2]));
    }
    c->SetTypedComponent(i, 0, static_cast<float>(st[2][0]));
    c->SetTypedComponent(i, 1, static_cast<float>(st[2][1]));
  }
  mesh->GetPointData()->AddArray(ab);
  mesh->GetPointData()->AddArray(c);
  return true;
}

// Draws `actor` with the object-space normal map `map` (vtkMIMeshNormalMapBake's encoding),
// looked up at the points' texture coordinates: each fragment's normal is the map's, taken
// into view coordinates by the mapper's own normal matrix (normalMatrix, which the fragment
// shader of a mapper with normals declares), instead of the interpolated vertex
// normal; the map does not tint the colour.
//
// With `charts` (AddCharts' arrays on the mapper's mesh) the lookup stays in the fragment's
// own chart: its texture coordinate's barycentric coordinates in its triangle's chart are
// clamped to 0 and made to sum to 1 again (a point of the chart, near the one outside). Across a
// triangle much thinner on the screen than in the atlas (a patch squeezed on its input), the
// interpolated coordinate can land texels away from the triangle, in the gutter or another face's
// chart, and the pixel takes a normal from elsewhere on the surface: a dark dot.
void UseNormalMap(vtkActor* actor, vtkPolyDataMapper* mapper, vtkImageData* map, bool charts)
{
  vtkNew<vtkTexture> texture;
  texture->SetInputData(map);
  texture->InterpolateOn();
  texture->EdgeClampOn();
  texture->RepeatOff();
  actor->GetProperty()->SetTexture("mimeshNormalMap", texture);
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  std::string lookup = "tcoordVCVSOutput";
  if (charts)
  {
    mapper->MapDataArrayToVertexAttribute(
      "mimeshChartAB", ChartAB, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
    mapper->MapDataArrayToVertexAttribute(
      "mimeshChartC", ChartC, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
    shaders->AddVertexShaderReplacement("//VTK::TCoord::Dec", true,
      "//VTK::TCoord::Dec\n"
      "in vec4 mimeshChartAB;\n"
      "in vec2 mimeshChartC;\n"
      "out vec4 mimeshChartABVSOutput;\n"
      "out vec2 mimeshChartCVSOutput;\n",
      false);
    shaders->AddVertexShaderReplacement("//VTK::TCoord::Impl", true,
      "//VTK::TCoord::Impl\n"
      "  mimeshChartABVSOutput = mimeshChartAB;\n"
      "  mimeshChartCVSOutput = mimeshChartC;\n",
      false);
    shaders->AddFragmentShaderReplacement("//VTK::TCoord::Dec", true,
      "//VTK::TCoord::Dec\n"
      "in vec4 mimeshChartABVSOutput;\n"
      "in vec2 mimeshChartCVSOutput;\n"
      "vec2 mimeshInChart(vec2 st)\n"
      "{\n"
      "  vec2 a = mimeshChartABVSOutput.xy, b = mimeshChartABVSOutput.zw;\n"
      "  vec2 c = mimeshChartCVSOutput;\n"
      "  vec2 e1 = b - a, e2 = c - a, d = st - a;\n"
      "  float area = e1.x * e2.y - e2.x * e1.y;\n"
      "  if (area == 0.0) { return st; }\n"
      "  float u = (d.x * e2.y - e2.x * d.y) / area;\n"
      "  float v = (e1.x * d.y - d.x * e1.y) / area;\n"
      "  vec3 w = max(vec3(1.0 - u - v, u, v), vec3(0.0));\n"
      "  w /= w.x + w.y + w.z;\n"
      "  return w.x * a + w.y * b + w.z * c;\n"
      "}\n",
      false);
    lookup = "mimeshInChart(tcoordVCVSOutput)";
  }
  shaders->AddFragmentShaderReplacement("//VTK::Normal::Impl", false,
    "//VTK::Normal::Impl\n"
    "  normalVCVSOutput = normalize(normalMatrix *\n"
    "    (texture(mimeshNormalMap, " +
      lookup +
      ").rgb * 2.0 - 1.0));\n"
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

namespace
{
using Point3 = std::array<double, 3>;

// A marker input: points (vertices) only, no faces or lines.
bool IsMarkers(vtkPolyData* p)
{
  return p->GetNumberOfVerts() > 0 && p->GetNumberOfPolys() + p->GetNumberOfStrips() == 0 &&
         p->GetNumberOfLines() == 0;
}

// A sphere of `radius` round every point of `markers`, coloured by its point array "Colors"
// (RGB) where it has one, else red.
vtkSmartPointer<vtkPolyData> MarkerSpheres(vtkPolyData* markers, double radius)
{
  const int rings = 10, segments = 16;
  auto* colors = vtkUnsignedCharArray::SafeDownCast(markers->GetPointData()->GetArray("Colors"));
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("Colors");
  rgb->SetNumberOfComponents(3);
  const double pi = std::acos(-1.0);
  for (vtkIdType m = 0; m < markers->GetNumberOfPoints(); ++m)
  {
    double c[3];
    markers->GetPoint(m, c);
    unsigned char colour[3] = { 220, 30, 30 };
    if (colors && colors->GetNumberOfComponents() >= 3)
    {
      for (int d = 0; d < 3; ++d)
      {
        colour[d] = colors->GetValue(m * colors->GetNumberOfComponents() + d);
      }
    }
    const vtkIdType first = points->GetNumberOfPoints();
    for (int i = 0; i <= rings; ++i)
    {
      const double theta = pi * i / rings;
      for (int j = 0; j < segments; ++j)
      {
        const double phi = 2.0 * pi * j / segments;
        points->InsertNextPoint(c[0] + radius * std::sin(theta) * std::cos(phi),
          c[1] + radius * std::sin(theta) * std::sin(phi), c[2] + radius * std::cos(theta));
        rgb->InsertNextTypedTuple(colour);
      }
    }
    for (int i = 0; i < rings; ++i)
    {
      for (int j = 0; j < segments; ++j)
      {
        const vtkIdType a = first + i * segments + j, b = first + i * segments + (j + 1) % segments;
        polys->InsertNextCell({ a, a + segments, b + segments });
        polys->InsertNextCell({ a, b + segments, b });
      }
    }
  }
  auto spheres = vtkSmartPointer<vtkPolyData>::New();
  spheres->SetPoints(points);
  spheres->SetPolys(polys);
  spheres->GetPointData()->AddArray(rgb);
  return spheres;
}

// True when the segment from a to b crosses a triangle of `surfaces` (Moller and Trumbore),
// short of b.
bool Blocked(const std::vector<vtkPolyData*>& surfaces, const Point3& a, const Point3& b)
{
  const Point3 d = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  for (vtkPolyData* s : surfaces)
  {
    auto it = vtk::TakeSmartPointer(s->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* pts;
      it->GetCurrentCell(n, pts);
      for (vtkIdType f = 1; f + 1 < n; ++f)
      {
        Point3 p0, p1, p2;
        s->GetPoint(pts[0], p0.data());
        s->GetPoint(pts[f], p1.data());
        s->GetPoint(pts[f + 1], p2.data());
        const Point3 e1 = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
        const Point3 e2 = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
        const Point3 h = { d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2],
          d[0] * e2[1] - d[1] * e2[0] };
        const double det = e1[0] * h[0] + e1[1] * h[1] + e1[2] * h[2];
        if (std::abs(det) < 1e-300)
        {
          continue;
        }
        const Point3 q0 = { a[0] - p0[0], a[1] - p0[1], a[2] - p0[2] };
        const double u = (q0[0] * h[0] + q0[1] * h[1] + q0[2] * h[2]) / det;
        if (u < 0.0 || u > 1.0)
        {
          continue;
        }
        const Point3 q = { q0[1] * e1[2] - q0[2] * e1[1], q0[2] * e1[0] - q0[0] * e1[2],
          q0[0] * e1[1] - q0[1] * e1[0] };
        const double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
        const double t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
        if (v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < 1.0)
        {
          return true;
        }
      }
    }
  }
  return false;
}

// The labels (point array "Labels") of `markers` whose spheres are seen from the camera, as
// text beside them: projected with the camera for an image of aspect `aspect`.
void AddLabels(vtkRenderer* renderer, vtkPolyData* markers, double radius,
  const std::vector<vtkPolyData*>& surfaces, int width, int height)
{
  auto* labels = vtkStringArray::SafeDownCast(markers->GetPointData()->GetAbstractArray("Labels"));
  if (!labels)
  {
    return;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* m =
    camera->GetCompositeProjectionTransformMatrix(double(width) / double(height), -1.0, 1.0);
  Point3 eye;
  camera->GetPosition(eye.data());
  for (vtkIdType i = 0; i < markers->GetNumberOfPoints() && i < labels->GetNumberOfValues(); ++i)
  {
    Point3 c;
    markers->GetPoint(i, c.data());
    Point3 toEye = { eye[0] - c[0], eye[1] - c[1], eye[2] - c[2] };
    const double length =
      std::sqrt(toEye[0] * toEye[0] + toEye[1] * toEye[1] + toEye[2] * toEye[2]);
    if (!(length > radius))
    {
      continue;
    }
    // Seen when the sphere's point nearest the camera, or one of four points round its
    // outline (half-way out, towards the camera), has no surface in front of it.
    const Point3 w = { toEye[0] / length, toEye[1] / length, toEye[2] / length };
    const Point3 a = std::abs(w[0]) < 0.9 ? Point3{ 1.0, 0.0, 0.0 } : Point3{ 0.0, 1.0, 0.0 };
    Point3 u = { w[1] * a[2] - w[2] * a[1], w[2] * a[0] - w[0] * a[2], w[0] * a[1] - w[1] * a[0] };
    const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    u = { u[0] / ul, u[1] / ul, u[2] / ul };
    const Point3 v = { w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2],
      w[0] * u[1] - w[1] * u[0] };
    bool seen = false;
    const double side[5][2] = { { 0, 0 }, { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
    for (int s = 0; s < 5 && !seen; ++s)
    {
      const double out = s == 0 ? 1.0 : 0.85; // along w; 0.5 across
      Point3 q;
      for (int d = 0; d < 3; ++d)
      {
        q[d] = c[d] + radius * (out * w[d] + 0.5 * (side[s][0] * u[d] + side[s][1] * v[d]));
      }
      seen = !Blocked(surfaces, eye, q);
    }
    if (!seen)
    {
      continue;
    }
    double clip[4] = { c[0], c[1], c[2], 1.0 };
    m->MultiplyPoint(clip, clip);
    if (!(clip[3] > 0.0))
    {
      continue;
    }
    vtkNew<vtkTextActor> text;
    text->SetInput(labels->GetValue(i).c_str());
    vtkTextProperty* p = text->GetTextProperty();
    p->SetFontSize(std::max(12, height / 40));
    p->BoldOn();
    p->SetColor(0.0, 0.0, 0.0);
    p->SetBackgroundColor(1.0, 1.0, 1.0);
    p->SetBackgroundOpacity(0.75);
    p->SetVerticalJustificationToCentered();
    const double x = 0.5 * (clip[0] / clip[3] + 1.0) * width;
    const double y = 0.5 * (clip[1] / clip[3] + 1.0) * height;
    text->SetDisplayPosition(static_cast<int>(x) + std::max(6, height / 60), static_cast<int>(y));
    renderer->AddActor2D(text);
  }
}
}

//------------------------------------------------------------------------------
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
  const std::string badIds = vtkMIMeshCheck::CheckInputPointIds(this, inputVector);
  if (!badIds.empty())
  {
    return vtkMIMeshRefusal::Refuse(this, this->LastError, output, badIds);
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(this->Background);
  // Markers are spheres of a size relative to what is framed; labels are placed once the
  // camera is set.
  std::vector<vtkPolyData*> surfaces, markers;
  for (int i = 0; i < n; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    if (input && input->GetNumberOfPoints() > 0)
    {
      (IsMarkers(input) ? markers : surfaces).push_back(input);
    }
  }
  vtkBoundingBox box;
  if (this->FrameBounds[0] <= this->FrameBounds[1])
  {
    box.SetBounds(this->FrameBounds);
  }
  else
  {
    for (vtkPolyData* s : surfaces.empty() ? markers : surfaces)
    {
      box.AddBounds(s->GetBounds());
    }
  }
  const double radius = this->MarkerRadius * box.GetDiagonalLength();
  for (int i = 0; i < n; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      continue;
    }
    vtkNew<vtkPolyData> copy; // the mapper must not hold on to the pipeline's data
    copy->ShallowCopy(IsMarkers(input) ? MarkerSpheres(input, radius).Get() : input);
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
      UseNormalMap(actor, mapper, map, atlas && AddCharts(copy));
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

  for (vtkPolyData* m : markers)
  {
    AddLabels(renderer, m, radius, surfaces, this->Width, this->Height);
  }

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
  os << indent << "MarkerRadius: " << this->MarkerRadius << "\n";
  os << indent << "ColorByPatch, ColorByFolds: " << this->ColorByPatch << ", " << this->ColorByFolds
     << "\n";
}
