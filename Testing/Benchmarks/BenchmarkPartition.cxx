// Benchmark of the patch partition and the parameterization (issue 3), with CGAL doing the
// same jobs in the same run as the peer: exact geodesic curves (Surface_mesh_shortest_path)
// and CGAL's mean-value parameterizer (Floater 2003, circular border: CGAL has no triangle
// border) on the same patches. One thread (vtkSMPTools::Initialize(1)); medians of N runs.
//
//   build/bin/mimesh_benchmark_partition [MESH.off] [RUNS]
//
// Default mesh: homer.off subdivided once (4-to-1, 39,424 triangles), base mesh of 27 vertices
// (50 faces) proposed by vtkMIMeshProposeBaseMesh on the same mesh.
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshBaseTopology.h"
#include "vtkMIMeshExactGeodesic.h"
#include "vtkMIMeshParameterize.h"
#include "vtkMIMeshPatchPartition.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshReader.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace SMP = CGAL::Surface_mesh_parameterization;

double Seconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Thread CPU time: unlike the wall-clock figures it leaves out the time the thread waits for a
// core, so that A/B comparisons hold on a busy shared machine.
double CpuSeconds(const std::function<void()>& f)
{
  timespec t0, t1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  f();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  return double(t1.tv_sec - t0.tv_sec) + 1e-9 * double(t1.tv_nsec - t0.tv_nsec);
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The given cells (one patch) as a CGAL mesh.
Mesh ToCGAL(vtkPolyData* poly, const std::vector<vtkIdType>& cells)
{
  Mesh m;
  std::map<vtkIdType, Mesh::Vertex_index> map;
  for (vtkIdType c : cells)
  {
    vtkIdType n;
    const vtkIdType* ids;
    poly->GetCellPoints(c, n, ids);
    Mesh::Vertex_index v[3];
    for (int i = 0; i < 3; ++i)
    {
      auto it = map.find(ids[i]);
      if (it == map.end())
      {
        double p[3];
        poly->GetPoint(ids[i], p);
        it = map.emplace(ids[i], m.add_vertex(Kernel::Point_3(p[0], p[1], p[2]))).first;
      }
      v[i] = it->second;
    }
    m.add_face(v[0], v[1], v[2]);
  }
  return m;
}
// The settings the environment asks for (see Testing/Benchmarks/README.md).
void ApplyEnvironment(vtkMIMeshPatchPartition* partition)
{
  if (const char* steiner =
        std::getenv("MIMESH_BENCH_STEINER")) // "points,rings" to compare settings
  {
    int points = partition->GetSteinerPoints(), rings = partition->GetCorridorRings();
    std::sscanf(steiner, "%d,%d", &points, &rings);
    partition->SetSteinerPoints(points);
    partition->SetCorridorRings(rings);
  }
  if (const char* weights =
        std::getenv("MIMESH_BENCH_WEIGHTS")) // "coarse,refined" heuristic weights
  {
    double coarse = 1.0, refined = 1.0;
    std::sscanf(weights, "%lf,%lf", &coarse, &refined);
    partition->SetCoarseHeuristicWeight(coarse);
    partition->SetRefinedHeuristicWeight(refined);
  }
  if (const char* straighten = std::getenv("MIMESH_BENCH_STRAIGHTEN")) // 0: without the funnel
  {
    partition->SetStraightenCurves(std::atoi(straighten));
  }
}

// CGAL's mean-value parameterization (circular border) of each patch of `cutMesh`, timed
// `runs` times.
std::vector<double> CgalParameterizeSeconds(
  vtkPolyData* cutMesh, vtkIdType numberOfPatches, int runs)
{
  auto* patchIds =
    vtkIdTypeArray::SafeDownCast(cutMesh->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId()));
  std::vector<std::vector<vtkIdType>> patchCells(numberOfPatches);
  for (vtkIdType c = 0; c < cutMesh->GetNumberOfCells(); ++c)
  {
    patchCells[patchIds->GetValue(c)].push_back(c);
  }
  std::vector<Mesh> patches;
  for (const auto& cells : patchCells)
  {
    patches.push_back(ToCGAL(cutMesh, cells));
  }
  std::vector<double> cgalParam;
  for (int r = 0; r < runs; ++r)
  {
    cgalParam.push_back(Seconds(
      [&]
      {
        for (Mesh& m : patches)
        {
          using Halfedge = boost::graph_traits<Mesh>::halfedge_descriptor;
          const Halfedge border = CGAL::Polygon_mesh_processing::longest_border(m).first;
          auto uv = m.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
          using Border = SMP::Circular_border_arc_length_parameterizer_3<Mesh>;
          using Parameterizer = SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border>;
          SMP::parameterize(m, Parameterizer(), border, uv);
          m.remove_property_map(uv);
        }
      }));
  }

  return cgalParam;
}
} // namespace

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MIMESH_MESH_DIR) + "/homer.off";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  vtkSMPTools::Initialize(1);

  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(reader->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(1);
  subdivide->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(subdivide->GetOutput());
  mesh->GetPointData()->Initialize();
  mesh->GetCellData()->Initialize();

  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(27);
  propose->AddInputData(mesh);
  propose->AddInputData(mesh);
  propose->Update();
  vtkPolyData* base = propose->GetOutput();
  std::printf("mesh: %s subdivided once: %lld vertices, %lld triangles; base mesh: %lld vertices, "
              "%lld faces\n",
    file.c_str(), (long long)mesh->GetNumberOfPoints(), (long long)mesh->GetNumberOfPolys(),
    (long long)base->GetNumberOfPoints(), (long long)base->GetNumberOfPolys());

  std::vector<double> trace, cut, param, paramUpdate, partitionCpu;
  // The stages wired by hand, not through vtkMIMeshPipeline: the mesh and its base mesh are
  // made in memory here (subdivided, proposed), and the pipeline reads its inputs from files.
  vtkNew<vtkMIMeshPatchPartition> partition;
  ApplyEnvironment(partition);
  partition->SetInputData(0, mesh);
  partition->SetInputData(1, base);
  // The same with plain A* in both searches (weights 1) and a corridor of 12 rings, the
  // defaults before the weights, measured in the same runs.
  vtkNew<vtkMIMeshPatchPartition> plain;
  plain->SetCoarseHeuristicWeight(1.0);
  plain->SetRefinedHeuristicWeight(1.0);
  plain->SetCorridorRings(12);
  plain->SetInputData(0, mesh);
  plain->SetInputData(1, base);
  std::vector<double> plainTrace;
  // Eq. (1) alone, the job CGAL's parameterizer does; and with the filter's default rounds of
  // stretch reduction after it, what the pipeline runs.
  vtkNew<vtkMIMeshParameterize> parameterize, stretched;
  parameterize->SetStretchIterations(0);
  for (vtkMIMeshParameterize* p : { parameterize.Get(), stretched.Get() })
  {
    p->SetInputConnection(partition->GetOutputPort(0));
    p->SetInputData(1, base);
  }
  std::vector<double> stretchedParam;
  for (int r = 0; r < runs; ++r)
  {
    partition->Modified();
    partitionCpu.push_back(CpuSeconds([&] { partition->Update(); }));
    if (!partition->GetLastError().empty())
    {
      std::fprintf(stderr, "partition failed: %s\n", partition->GetLastError().c_str());
      return 1;
    }
    trace.push_back(partition->GetTraceTime());
    plain->Modified();
    plain->Update();
    plainTrace.push_back(plain->GetTraceTime());
    cut.push_back(partition->GetCutTime());
    paramUpdate.push_back(Seconds([&] { parameterize->Update(); }));
    param.push_back(parameterize->GetSolveTime());
    stretched->Update();
    stretchedParam.push_back(stretched->GetSolveTime());
  }
  vtkPolyData* cutMesh = partition->GetOutput(0);
  double ourLength = 0.0, plainLength = 0.0;
  for (vtkIdType e = 0; e < partition->GetNumberOfCurves(); ++e)
  {
    ourLength += partition->GetCurveLength(e);
    plainLength += plain->GetCurveLength(e);
  }
  if (std::getenv("MIMESH_BENCH_NO_PEERS")) // quick comparisons of settings: no CGAL runs
  {
    // The total length to 10 digits: an optimization that keeps the paths keeps it exactly.
    std::printf(
      "traced %.1f ms, cut %.1f ms, parameterized %.1f ms (filter Update %.1f ms; %.1f ms with %d "
      "rounds of stretch reduction), partition Update %.1f ms CPU (medians of %d); curve length "
      "%.10f; plain A* %.1f ms, curve length %.10f\n",
      1000.0 * Median(trace), 1000.0 * Median(cut), 1000.0 * Median(param),
      1000.0 * Median(paramUpdate), 1000.0 * Median(stretchedParam),
      stretched->GetStretchIterations(), 1000.0 * Median(partitionCpu), runs, ourLength,
      1000.0 * Median(plainTrace), plainLength);
    return 0;
  }

  // CGAL: exact geodesics between the corners of every curve, one sequence tree per base
  // vertex with a larger neighbour (vtkMIMeshExactGeodesic, the oracle the tests use).
  vtkNew<vtkMIMeshBaseTopology> topo;
  topo->Build(base);
  vtkNew<vtkMIMeshExactGeodesic> exact;
  exact->SetMesh(mesh);
  std::vector<double> ratios;
  const double cgalGeodesic = Seconds([&] { ratios = exact->CurveRatios(base, 0, partition); });
  double exactLength = 0.0;
  for (vtkIdType e = 0; e < static_cast<vtkIdType>(ratios.size()); ++e)
  {
    exactLength += partition->GetCurveLength(e) / ratios[e];
  }

  // CGAL: mean-value parameterization of each patch of our cut mesh (circular border).
  const std::vector<double> cgalParam =
    CgalParameterizeSeconds(cutMesh, topo->GetNumberOfFaces(), std::min(runs, 3));

  std::printf(
    "\n| stage (one thread, median of %d) | MIMesh | CGAL peer | ratio |\n|---|---|---|---|\n",
    runs);
  std::printf("| all %lld curves traced | %.1f ms | %.1f ms (exact geodesics) | %.0fx faster |\n",
    (long long)topo->GetNumberOfEdges(), 1000.0 * Median(trace), 1000.0 * cgalGeodesic,
    cgalGeodesic / Median(trace));
  std::printf("| the same with plain A* (heuristic weights 1, corridor of 12 rings) | %.1f ms | | "
              "%.0fx faster |\n",
    1000.0 * Median(plainTrace), cgalGeodesic / Median(plainTrace));
  std::printf("| cutting and gathering patches | %.1f ms | - | - |\n", 1000.0 * Median(cut));
  std::printf("| all %lld patches parameterized (solve), eq. (1) | %.1f ms | %.1f ms (mean value, "
              "circle) | %.1fx |\n",
    (long long)topo->GetNumberOfFaces(), 1000.0 * Median(param), 1000.0 * Median(cgalParam),
    Median(cgalParam) / Median(param));
  std::printf(
    "| the same, then up to %d rounds of stretch reduction (%lld kept) | %.1f ms | - | - |\n",
    stretched->GetStretchIterations(), (long long)stretched->GetNumberOfStretchIterations(),
    1000.0 * Median(stretchedParam));
  std::printf(
    "| parameterize filter, whole Update() | %.1f ms | | |\n", 1000.0 * Median(paramUpdate));
  std::printf("\ncurve length, all curves: %.6f (ours) vs %.6f (exact): +%.3f%%; with plain A*: "
              "%.6f (+%.3f%%)\n",
    ourLength, exactLength, 100.0 * (ourLength / exactLength - 1.0), plainLength,
    100.0 * (plainLength / exactLength - 1.0));
  std::printf("cut mesh: %lld vertices, %lld triangles; flipped parameter triangles: %lld\n",
    (long long)cutMesh->GetNumberOfPoints(), (long long)cutMesh->GetNumberOfPolys(),
    (long long)parameterize->GetNumberOfFlippedTriangles());
  return 0;
}
