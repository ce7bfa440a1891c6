// The known map of a synthetic pair (Data/Synthetic.md), shared by TestGroundTruth and
// mimesh_benchmark_foldovers: its sidecar, and how far a MIMesh's second shapes lie from the
// map applied to its first (header only: the benchmarks do not link the test helpers).
#ifndef GroundTruthSupport_h
#define GroundTruthSupport_h

#include "vtkMIMeshHierarchy.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkMath.h"
#include "vtkPolyData.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace mimesh_ground_truth
{
/// The deformation D of a synthetic pair, as its sidecar (NAME.json) records it.
struct KnownMap
{
  bool Valid = false;
  int Deformation = 0;
  double Amount = 0.0;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

inline KnownMap ReadSidecar(const std::string& file)
{
  KnownMap m;
  std::ifstream in(file);
  const nlohmann::json sidecar = nlohmann::json::parse(in, nullptr, false);
  if (sidecar.is_discarded())
  {
    return m;
  }
  m.Deformation = vtkMIMeshSyntheticPair::GetDeformationFromName(
    sidecar["deformation"].get<std::string>().c_str());
  m.Amount = sidecar["amount"].get<double>();
  for (int i = 0; i < 6; ++i)
  {
    m.Bounds[i] = sidecar["reference_bounds"][i].get<double>();
  }
  m.Valid = true;
  return m;
}

/// |x2 - D(x1)| over the MIMesh's vertices, in % of the second input's bounding-box diagonal:
/// the maximum, the RMS, and the maximum over the base vertices. Failed is set where D does not
/// apply to a first shape.
struct Error
{
  double Max = 0.0, RMS = 0.0, CornerMax = 0.0;
  bool Failed = false;
};

inline Error Measure(vtkMIMeshHierarchy* h, vtkPolyData* second, const KnownMap& map)
{
  const double percent = 100.0 / second->GetLength();
  Error e;
  double sum2 = 0.0;
  for (vtkIdType v = 0; v < h->GetNumberOfVertices(); ++v)
  {
    double p0[3], p1[3], image[3];
    h->GetPosition(0, v, p0);
    h->GetPosition(1, v, p1);
    e.Failed = e.Failed || !vtkMIMeshSyntheticPair::ApplyDeformation(
                             map.Deformation, map.Amount, map.Bounds, p0, image);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(image, p1)) * percent;
    e.Max = std::max(e.Max, d);
    sum2 += d * d;
    if (v < h->GetNumberOfBaseVertices())
    {
      e.CornerMax = std::max(e.CornerMax, d);
    }
  }
  e.RMS = std::sqrt(sum2 / static_cast<double>(h->GetNumberOfVertices()));
  return e;
}
}

#endif
