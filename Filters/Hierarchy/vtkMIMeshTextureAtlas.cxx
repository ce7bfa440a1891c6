#include "vtkMIMeshTextureAtlas.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshTextureAtlas);

namespace
{
// The largest image size a texture can have here (OpenGL's common limit).
constexpr int MaximumSize = 16384;

// The half cell of face f in texel units (corners for c0, c1, c2; see the class doc).
void HalfCell(vtkIdType f, int columns, double width, double height, double corners[6])
{
  const vtkIdType cell = f / 2;
  const double x0 = width * static_cast<double>(cell % columns);
  const double y0 = height * static_cast<double>(cell / columns);
  const double x1 = x0 + width, y1 = y0 + height;
  const double even[6] = { x0, y0, x1, y0, x0, y1 };
  const double odd[6] = { x1, y1, x0, y1, x1, y0 };
  std::copy_n(f % 2 == 0 ? even : odd, 6, corners);
}

double Length(const double* a, const double* b)
{
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

// The inscribed circle's radius of triangle t (x0, y0, x1, y1, x2, y2) and its centre.
double Incircle(const double t[6], double centre[2])
{
  const double a = Length(t + 2, t + 4), b = Length(t, t + 4), c = Length(t, t + 2);
  const double perimeter = a + b + c;
  centre[0] = (a * t[0] + b * t[2] + c * t[4]) / perimeter;
  centre[1] = (a * t[1] + b * t[3] + c * t[5]) / perimeter;
  const double twiceArea = std::abs((t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]));
  return twiceArea / perimeter;
}
}

int vtkMIMeshTextureAtlas::GetNumberOfColumns() const
{
  const vtkIdType cells = (this->NumberOfFaces + 1) / 2;
  return std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(cells)))));
}

int vtkMIMeshTextureAtlas::GetNumberOfRows() const
{
  const vtkIdType cells = (this->NumberOfFaces + 1) / 2;
  const int columns = this->GetNumberOfColumns();
  return std::max(1, static_cast<int>((cells + columns - 1) / columns));
}

std::string vtkMIMeshTextureAtlas::Check() const
{
  if (this->NumberOfFaces < 1)
  {
    return "the atlas has no base faces to lay out";
  }
  if (this->Size < GetMinimumSize() || this->Size > MaximumSize)
  {
    return "a normal map of " + std::to_string(this->Size) + " x " + std::to_string(this->Size) +
           " texels is refused: the size must be from " + std::to_string(GetMinimumSize()) +
           " to " + std::to_string(MaximumSize);
  }
  double half[6], centre[2];
  HalfCell(0, this->GetNumberOfColumns(), double(this->Size) / this->GetNumberOfColumns(),
    double(this->Size) / this->GetNumberOfRows(), half);
  const int padding = this->GetPaddingTexels();
  if (Incircle(half, centre) < padding + 0.5)
  {
    return "a normal map of " + std::to_string(this->Size) + " x " + std::to_string(this->Size) +
           " texels is too small for " + std::to_string(this->NumberOfFaces) +
           " base faces with a padding of " + std::to_string(padding) +
           (padding == 1 ? " texel" : " texels") +
           ": each face's triangle would be under a texel across";
  }
  return {};
}

void vtkMIMeshTextureAtlas::GetFaceTriangle(vtkIdType f, double corners[6]) const
{
  const int columns = this->GetNumberOfColumns();
  HalfCell(f, columns, double(this->Size) / columns, double(this->Size) / this->GetNumberOfRows(),
    corners);
  // Shrunk about the incentre: every edge moves Padding texels inwards.
  double centre[2];
  const double r = Incircle(corners, centre);
  const int padding = this->GetPaddingTexels();
  const double scale = r > padding ? (r - padding) / r : 0.0;
  for (int i = 0; i < 3; ++i)
  {
    corners[2 * i] = centre[0] + scale * (corners[2 * i] - centre[0]);
    corners[2 * i + 1] = centre[1] + scale * (corners[2 * i + 1] - centre[1]);
  }
}

void vtkMIMeshTextureAtlas::MapToTexel(vtkIdType f, const double uv[2], double xy[2]) const
{
  double t[6];
  this->GetFaceTriangle(f, t);
  const double w0 = (1.0 - uv[0]) - uv[1];
  xy[0] = w0 * t[0] + uv[0] * t[2] + uv[1] * t[4];
  xy[1] = w0 * t[1] + uv[0] * t[3] + uv[1] * t[5];
}

void vtkMIMeshTextureAtlas::MapToTextureCoordinate(
  vtkIdType f, const double uv[2], double st[2]) const
{
  this->MapToTexel(f, uv, st);
  st[0] /= this->Size;
  st[1] /= this->Size;
}

double vtkMIMeshTextureAtlas::GetCoveredFraction() const
{
  double area = 0.0;
  for (vtkIdType f = 0; f < this->NumberOfFaces; ++f)
  {
    double t[6];
    this->GetFaceTriangle(f, t);
    area += 0.5 * std::abs((t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]));
  }
  return area / (double(this->Size) * this->Size);
}

void vtkMIMeshTextureAtlas::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfFaces: " << this->NumberOfFaces << "\n";
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
}
