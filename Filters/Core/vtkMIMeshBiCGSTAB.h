// Private to MIMesh::FiltersCore (the parameterization's solve of eq. (1)): BiCGSTAB on the
// two right sides of eq. (1), u and v, at once.
//
// Eigen's BiCGSTAB solves a matrix of right sides column by column: each column's matrix
// products and preconditioner cycles read the whole matrix (and, with the multigrid, every
// level's) once more. Here both columns run in lockstep: every step that reads the matrix
// does it for both, so the matrix is read half as often and the two columns' independent
// arithmetic fills the processor's pipelines (a Gauss-Seidel sweep of one column is a chain
// of dependent operations). Each column's own arithmetic is Eigen 3.4's
// (Eigen/src/IterativeLinearSolvers/BiCGSTAB.h: the same steps, restarts, stopping test and
// iteration cap) on the same values, so the solutions are Eigen's to the last bit
// (TestMultigrid checks it); a column that has converged stops while the other goes on.
#ifndef vtkMIMeshBiCGSTAB_h
#define vtkMIMeshBiCGSTAB_h

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <vector>

namespace mimesh
{
namespace solve
{
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// A preconditioner applied to `count` (1 or 2) right sides b[c] at once, into x[c].
class Preconditioner
{
public:
  virtual ~Preconditioner() = default;
  virtual void Apply(int count, const double* const* b, double* const* x) const = 0;
};

/// Eigen's DiagonalPreconditioner: x = b / diagonal (1 where the diagonal is missing or 0).
class JacobiPreconditioner : public Preconditioner
{
public:
  void Compute(const RowMatrix& matrix);
  void Apply(int count, const double* const* b, double* const* x) const override;

private:
  std::vector<double> InverseDiagonal;
};

/// Solves matrix * x = rhs (compressed, square; rhs with one or two columns) from the start
/// x holds, to a relative residual of `tolerance` in every column, in at most maxIterations
/// steps per column (-1: twice the matrix's size, Eigen's default). Success when every
/// column converged, NoConvergence otherwise (as Eigen's info()).
Eigen::ComputationInfo BiCGSTAB(const RowMatrix& matrix, const Preconditioner& preconditioner,
  const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, double tolerance,
  Eigen::Index maxIterations = -1);
}
}

#endif
