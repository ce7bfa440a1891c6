// Benchmark of the parameterization (section 3.2, eq. (1)) on the largest octahedron fixture
// of the unit suite (TestParameterizeFixture.h: n = 66, jittered on the sphere, 8 n^2 =
// 34,848 triangles): the median of RUNS executions of Update(), and of the weights and solves
// within it (GetSolveTime), for each solver and weighting; each run is also checked for flips.
//
//   build/bin/mimesh_benchmark_parameterize [N] [RUNS]
#include "TestParameterizeFixture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace mimesh_test;

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 66;
  const int runs = std::max(1, argc > 2 ? std::atoi(argv[2]) : 5);
  const Octahedron o = MakeOctahedron(n, Shape::Jittered);
  std::printf("octahedron n=%d, jittered: %lld triangles, %d runs\n", n,
    static_cast<long long>(o.Cut->GetNumberOfCells()), runs);
  std::printf("%-9s %-17s %9s %17s %28s %6s\n", "solver", "weights", "unknowns", "median Update ms",
    "median weights and solve ms", "flips");
  int status = 0;
  for (int solver :
    { vtkMIMeshParameterize::SOLVER_ITERATIVE, vtkMIMeshParameterize::SOLVER_DIRECT })
  {
    for (int w : AllWeights)
    {
      vtkNew<vtkMIMeshParameterize> filter;
      filter->SetInputData(0, o.Cut);
      filter->SetBaseData(o.Base);
      filter->SetWeights(w);
      filter->SetSolver(solver);
      std::vector<double> update, solve;
      for (int run = 0; run < runs; ++run)
      {
        filter->Modified();
        const auto start = std::chrono::steady_clock::now();
        filter->Update();
        update.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        solve.push_back(filter->GetSolveTime());
        if (filter->GetNumberOfFlippedTriangles() != 0 || !filter->GetIsBijective())
        {
          status = 1; // the unit suite's fixtures have none: say so, and go on measuring
        }
      }
      std::sort(update.begin(), update.end());
      std::sort(solve.begin(), solve.end());
      std::printf("%-9s %-17s %9lld %17.1f %28.1f %6lld\n",
        solver == vtkMIMeshParameterize::SOLVER_DIRECT ? "SparseLU" : "BiCGSTAB", WeightName(w),
        static_cast<long long>(filter->GetNumberOfInteriorPoints()), 1e3 * update[runs / 2],
        1e3 * solve[runs / 2], static_cast<long long>(filter->GetNumberOfFlippedTriangles()));
    }
  }
  return status;
}
