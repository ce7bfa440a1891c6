// The parameterization's multigrid preconditioner (vtkMIMeshMultigrid.h, private to
// MIMesh::FiltersCore) on systems of the shape of eq. (1) (MultigridGridSystem.h). What must hold:
// the solve agrees with SparseLU, and the iterations stay nearly flat as the grid grows (that is
// what makes the solve near-linear; Jacobi's grow like n).
#include "MultigridGridSystem.h"
#include "vtkMIMeshBiCGSTAB.h"
#include "vtkMIMeshMultigrid.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>

#include <gtest/gtest.h>

namespace
{
using namespace mimesh_test;

long Iterations(const GridSystem& s, Eigen::MatrixXd* x = nullptr)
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
    const GridSystem s = MakeGridSystem(70, anisotropy);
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
    const long small = Iterations(MakeGridSystem(64, anisotropy));
    const long large = Iterations(MakeGridSystem(256, anisotropy));
    EXPECT_LE(large, 2 * small) << "anisotropy " << anisotropy;
    EXPECT_LE(small, 40) << "anisotropy " << anisotropy;
  }
}

TEST(Multigrid, HasSeveralLevelsAndRefusesAZeroDiagonalOrAStalledCoarsening)
{
  mimesh::solve::AggregationMultigrid multigrid;
  multigrid.compute(MakeGridSystem(64, 1.0).A);
  EXPECT_EQ(multigrid.info(), Eigen::Success);
  EXPECT_GE(multigrid.GetNumberOfLevels(), 3) << "4,096 unknowns down to at most 150";
  RowMatrix singular(400, 400);
  singular.setIdentity();
  singular.coeffRef(17, 17) = 0.0;
  multigrid.compute(singular);
  EXPECT_EQ(multigrid.info(), Eigen::NumericalIssue);
  // No couplings at all: nothing to aggregate, and 1,000 unknowns are not factored densely.
  RowMatrix diagonal(1000, 1000);
  diagonal.setIdentity();
  multigrid.compute(diagonal);
  EXPECT_EQ(multigrid.info(), Eigen::NumericalIssue);
  // 400 of them are (a level of at most 4 x 150 unknowns).
  RowMatrix small(400, 400);
  small.setIdentity();
  multigrid.compute(small);
  EXPECT_EQ(multigrid.info(), Eigen::Success);
  EXPECT_EQ(multigrid.GetNumberOfLevels(), 1);
}

// vtkMIMeshBiCGSTAB.h solves both columns at once: each must be what Eigen's BiCGSTAB gives,
// to the last bit (same steps on the same values), with either preconditioner, from zero and
// from a guess, and also where one column is zero or converges long before the other.
TEST(Multigrid, BothColumnsAtOnceAreEigensBiCGSTABToTheLastBit)
{
  for (const int size : { 12, 45, 64 })
  {
    GridSystem s = MakeGridSystem(size, size == 45 ? 30.0 : 1.0, 7);
    if (size == 12)
    {
      s.B.col(1).setZero();
    }
    if (size == 64)
    {
      s.B.col(1) = s.A * Eigen::VectorXd::Constant(s.A.rows(), 0.5); // converges at once
    }
    const Eigen::MatrixXd guess = Eigen::MatrixXd::Constant(s.A.rows(), 2, 0.25) + 1e-3 * s.B;
    for (const bool warm : { false, true })
    {
      Eigen::BiCGSTAB<RowMatrix, mimesh::solve::AggregationMultigrid> eigenMultigrid;
      eigenMultigrid.setTolerance(1e-13);
      eigenMultigrid.compute(s.A);
      const Eigen::MatrixXd expectMultigrid =
        warm ? Eigen::MatrixXd(eigenMultigrid.solveWithGuess(s.B, guess))
             : Eigen::MatrixXd(eigenMultigrid.solve(s.B));
      Eigen::BiCGSTAB<RowMatrix> eigenJacobi;
      eigenJacobi.setTolerance(1e-13);
      eigenJacobi.compute(s.A);
      const Eigen::MatrixXd expectJacobi =
        warm ? Eigen::MatrixXd(eigenJacobi.solveWithGuess(s.B, guess))
             : Eigen::MatrixXd(eigenJacobi.solve(s.B));

      mimesh::solve::AggregationMultigrid multigrid;
      multigrid.compute(s.A);
      ASSERT_EQ(multigrid.info(), Eigen::Success);
      Eigen::MatrixXd x = warm ? guess : Eigen::MatrixXd::Zero(s.A.rows(), 2);
      EXPECT_EQ(mimesh::solve::BiCGSTAB(s.A, multigrid, s.B, x, 1e-13), eigenMultigrid.info());
      EXPECT_EQ(x, expectMultigrid) << size << " unknowns per side, warm " << warm;

      mimesh::solve::JacobiPreconditioner jacobi;
      jacobi.Compute(s.A);
      x = warm ? guess : Eigen::MatrixXd::Zero(s.A.rows(), 2);
      EXPECT_EQ(mimesh::solve::BiCGSTAB(s.A, jacobi, s.B, x, 1e-13), eigenJacobi.info());
      EXPECT_EQ(x, expectJacobi) << size << " unknowns per side, warm " << warm;
    }
  }
  // An iteration cap that stops the solve early is reported as Eigen reports it.
  const GridSystem s = MakeGridSystem(40, 1.0);
  mimesh::solve::JacobiPreconditioner jacobi;
  jacobi.Compute(s.A);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(s.A.rows(), 2);
  EXPECT_EQ(mimesh::solve::BiCGSTAB(s.A, jacobi, s.B, x, 1e-13, 3), Eigen::NoConvergence);
  Eigen::BiCGSTAB<RowMatrix> capped;
  capped.setTolerance(1e-13);
  capped.setMaxIterations(3);
  capped.compute(s.A);
  EXPECT_EQ(x, Eigen::MatrixXd(capped.solve(s.B)));
}
