// The parameterization's multigrid preconditioner (vtkMIMeshMultigrid.h, private to
// MIMesh::FiltersCore) on systems of the shape of eq. (1): every row of a triangulated n x n
// grid writes its point as a convex combination of its six neighbours, with random weights,
// and the points outside the grid fixed. What must hold: the solve agrees with SparseLU, and
// the iterations stay nearly flat as the grid grows (that is what makes the solve near-linear;
// Jacobi's grow like n).
#include "vtkMIMeshMultigrid.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace
{
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct System
{
  RowMatrix A;
  Eigen::MatrixXd B;
};

// `anisotropy` multiplies the weights along one grid direction (as stretch reduction does).
System GridSystem(int n, double anisotropy, unsigned seed = 1)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.5, 1.5);
  const int di[6] = { 1, -1, 0, 0, 1, -1 }, dj[6] = { 0, 0, 1, -1, 1, -1 };
  std::vector<Eigen::Triplet<double>> entries;
  System s{ RowMatrix(n * n, n * n), Eigen::MatrixXd::Zero(n * n, 2) };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      double w[6], sum = 0.0;
      for (int k = 0; k < 6; ++k)
      {
        w[k] = weight(random) * (k < 2 ? anisotropy : 1.0);
        sum += w[k];
      }
      const int row = i * n + j;
      entries.emplace_back(row, row, 1.0);
      for (int k = 0; k < 6; ++k)
      {
        const int a = i + di[k], b = j + dj[k];
        if (a < 0 || b < 0 || a >= n || b >= n)
        {
          s.B(row, 0) += w[k] / sum * (a + 1.0) / (n + 1);
          s.B(row, 1) += w[k] / sum * (b + 1.0) / (n + 1);
        }
        else
        {
          entries.emplace_back(row, a * n + b, -w[k] / sum);
        }
      }
    }
  }
  s.A.setFromTriplets(entries.begin(), entries.end());
  return s;
}

long Iterations(const System& s, Eigen::MatrixXd* x = nullptr)
{
  Eigen::BiCGSTAB<RowMatrix, mimesh::solve::AggregationMultigrid> solver;
  solver.setTolerance(1e-13);
  solver.compute(s.A);
  EXPECT_EQ(solver.preconditioner().info(), Eigen::Success);
  const Eigen::MatrixXd solution = solver.solve(s.B);
  EXPECT_EQ(solver.info(), Eigen::Success);
  if (x)
  {
    *x = solution;
  }
  return static_cast<long>(solver.iterations());
}
}

TEST(Multigrid, AgreesWithSparseLU)
{
  for (double anisotropy : { 1.0, 30.0 })
  {
    const System s = GridSystem(70, anisotropy);
    Eigen::MatrixXd x;
    Iterations(s, &x);
    const Eigen::SparseMatrix<double> columns = s.A;
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(columns);
    ASSERT_EQ(lu.info(), Eigen::Success);
    const Eigen::MatrixXd exact = lu.solve(s.B);
    EXPECT_LT((x - exact).cwiseAbs().maxCoeff(), 1e-10) << "anisotropy " << anisotropy;
  }
}

TEST(Multigrid, IterationsStayNearlyFlatAsTheGridGrows)
{
  // 4,096 and 65,536 unknowns: Jacobi's iterations grow about 4 times between them.
  for (double anisotropy : { 1.0, 30.0 })
  {
    const long small = Iterations(GridSystem(64, anisotropy));
    const long large = Iterations(GridSystem(256, anisotropy));
    EXPECT_LE(large, 2 * small) << "anisotropy " << anisotropy;
    EXPECT_LE(small, 40) << "anisotropy " << anisotropy;
  }
}

TEST(Multigrid, HasSeveralLevelsAndRefusesAZeroDiagonal)
{
  mimesh::solve::AggregationMultigrid multigrid;
  multigrid.compute(GridSystem(64, 1.0).A);
  EXPECT_EQ(multigrid.info(), Eigen::Success);
  EXPECT_GE(multigrid.GetNumberOfLevels(), 3) << "4,096 unknowns down to at most 150";
  RowMatrix singular(400, 400);
  singular.setIdentity();
  singular.coeffRef(17, 17) = 0.0;
  multigrid.compute(singular);
  EXPECT_EQ(multigrid.info(), Eigen::NumericalIssue);
}
