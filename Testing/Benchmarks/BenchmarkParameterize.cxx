// Benchmark of the parameterization (section 3.2, eq. (1)) on the largest octahedron fixture
// of the unit suite (TestParameterizeFixture.h: n = 66, jittered on the sphere, 8 n^2 =
// 34,848 triangles): the median of RUNS executions of Update(), and of the weights and solves
// within it (GetSolveTime), for each solver and weighting; each run is also checked for flips.
// Then the solve of eq. (1) alone on grid systems of 1k to 65k unknowns (MultigridGridSystem.h,
// as TestMultigrid), BiCGSTAB on both right sides at once with Jacobi's preconditioner against
// the multigrid's (vtkMIMeshBiCGSTAB.h, vtkMIMeshMultigrid.h), and Eigen's BiCGSTAB column by
// column with the multigrid: iterations (of the last column) and median milliseconds, one
// thread.
//
//   build/bin/mimesh_benchmark_parameterize [N] [RUNS]
#include "MultigridGridSystem.h"
#include "TestParameterizeFixture.h"
#include "vtkMIMeshBiCGSTAB.h"
#include "vtkMIMeshMultigrid.h"

#include <Eigen/IterativeLinearSolvers>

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

  // The solve of eq. (1) as the parameterization runs it: both right sides at once
  // (vtkMIMeshBiCGSTAB.h), with Jacobi's preconditioner or the multigrid; and Eigen's BiCGSTAB
  // with the multigrid, column by column (the same solution to the last bit), for the ratio.
  std::printf("\nBiCGSTAB on grid systems of two right sides (relative residual 1e-13), medians "
              "of %d runs, one thread\n",
    runs);
  std::printf("%9s %12s %9s %12s %9s %9s %14s\n", "unknowns", "Jacobi iter.", "ms", "multigrid it.",
    "ms", "setup ms", "Eigen's MG ms");
  auto seconds = [](auto&& f)
  {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return 1e3 * v[v.size() / 2];
  };
  for (int side : { 16, 23, 32, 45, 64, 128, 256 })
  {
    const GridSystem system = MakeGridSystem(side, 1.0);
    long jacobiIterations = 0, multigridIterations = 0;
    std::vector<double> jacobi, multigrid, setup, eigen;
    for (int run = 0; run < runs; ++run)
    {
      Eigen::MatrixXd x;
      jacobi.push_back(seconds(
        [&]
        {
          mimesh::solve::JacobiPreconditioner preconditioner;
          preconditioner.Compute(system.A);
          x = Eigen::MatrixXd::Zero(system.A.rows(), 2);
          status |=
            mimesh::solve::BiCGSTAB(system.A, preconditioner, system.B, x, 1e-13) == Eigen::Success
              ? 0
              : 1;
        }));
      mimesh::solve::AggregationMultigrid preconditioner;
      setup.push_back(seconds([&] { preconditioner.compute(system.A); }));
      multigrid.push_back(setup.back() + seconds(
                                           [&]
                                           {
                                             x = Eigen::MatrixXd::Zero(system.A.rows(), 2);
                                             status |=
                                               mimesh::solve::BiCGSTAB(system.A, preconditioner,
                                                 system.B, x, 1e-13) == Eigen::Success
                                                 ? 0
                                                 : 1;
                                           }));
      eigen.push_back(seconds(
        [&]
        {
          Eigen::BiCGSTAB<RowMatrix, mimesh::solve::AggregationMultigrid> aggregation;
          aggregation.setTolerance(1e-13);
          aggregation.compute(system.A);
          x = aggregation.solve(system.B);
          multigridIterations = static_cast<long>(aggregation.iterations());
        }));
      Eigen::BiCGSTAB<RowMatrix> plain;
      plain.setTolerance(1e-13);
      plain.compute(system.A);
      plain.solve(system.B);
      jacobiIterations = static_cast<long>(plain.iterations());
    }
    std::printf("%9d %12ld %9.2f %12ld %9.2f %9.2f %14.2f\n", side * side, jacobiIterations,
      median(jacobi), multigridIterations, median(multigrid), median(setup), median(eigen));
  }
  return status;
}
