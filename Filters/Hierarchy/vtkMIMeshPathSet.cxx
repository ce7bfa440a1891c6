#include "vtkMIMeshPathSet.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMIMeshPathSet);

void vtkMIMeshPathSet::SetNumberOfBaseVertices(vtkIdType n)
{
  n = std::max<vtkIdType>(n, 0);
  this->Offsets.assign(static_cast<size_t>(n), std::array<double, 6>{});
  this->Modified();
}

void vtkMIMeshPathSet::SetControlOffsets(vtkIdType v, const double c1[3], const double c2[3])
{
  if (v < 0 || v >= this->GetNumberOfBaseVertices())
  {
    return;
  }
  const std::array<double, 6> o = { c1[0], c1[1], c1[2], c2[0], c2[1], c2[2] };
  // Compared bit for bit (a NaN is a change too).
  if (!std::equal(o.begin(), o.end(), this->Offsets[v].begin(),
        [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }))
  {
    this->Offsets[v] = o;
    this->Modified();
  }
}

void vtkMIMeshPathSet::GetControlOffsets(vtkIdType v, double c1[3], double c2[3]) const
{
  const bool valid = v >= 0 && v < this->GetNumberOfBaseVertices();
  for (int j = 0; j < 3; ++j)
  {
    c1[j] = valid ? this->Offsets[v][j] : 0.0;
    c2[j] = valid ? this->Offsets[v][3 + j] : 0.0;
  }
}

void vtkMIMeshPathSet::Reset()
{
  this->SetNumberOfBaseVertices(this->GetNumberOfBaseVertices());
}

std::vector<vtkIdType> vtkMIMeshPathSet::GetEditedVertices() const
{
  std::vector<vtkIdType> edited;
  for (vtkIdType v = 0; v < this->GetNumberOfBaseVertices(); ++v)
  {
    const auto& o = this->Offsets[v];
    if (std::any_of(o.begin(), o.end(), [](double x) { return x != 0.0; }))
    {
      edited.push_back(v);
    }
  }
  return edited;
}

vtkIdType vtkMIMeshPathSet::GetFirstNonFiniteVertex() const
{
  for (vtkIdType v = 0; v < this->GetNumberOfBaseVertices(); ++v)
  {
    const auto& o = this->Offsets[v];
    if (!std::all_of(o.begin(), o.end(), [](double x) { return std::isfinite(x); }))
    {
      return v;
    }
  }
  return -1;
}

void vtkMIMeshPathSet::EvaluateOffset(vtkIdType v, double t, double offset[3]) const
{
  double c1[3], c2[3];
  this->GetControlOffsets(v, c1, c2);
  const double s = 1.0 - t;
  const double b1 = 3.0 * s * s * t, b2 = 3.0 * s * t * t; // the inner Bernstein polynomials
  for (int j = 0; j < 3; ++j)
  {
    offset[j] = b1 * c1[j] + b2 * c2[j];
  }
}

void vtkMIMeshPathSet::DeepCopy(vtkMIMeshPathSet* other)
{
  if (other && other != this)
  {
    this->From = other->From;
    this->To = other->To;
    this->Offsets = other->Offsets;
    this->Modified();
  }
}

void vtkMIMeshPathSet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBaseVertices: " << this->GetNumberOfBaseVertices() << "\n";
  os << indent << "From: " << this->From << "\n";
  os << indent << "To: " << this->To << "\n";
  os << indent << "EditedVertices: " << this->GetEditedVertices().size() << "\n";
}
