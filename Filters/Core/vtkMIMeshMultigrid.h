// Private to MIMesh::FiltersCore (the parameterization's solve of eq. (1)): an algebraic
// multigrid preconditioner for Eigen's iterative solvers, so that the number of BiCGSTAB
// iterations stays nearly flat as a patch grows, where Jacobi's grows like the square root of
// the patch's size (and the solve's time like its 1.5th power).
//
// The method is plain aggregation (Vanek, Mandel and Brezina 1996, without the smoothing of
// the prolongator; Notay 2010 for its use as a preconditioner):
// - Aggregates: a point whose strong neighbours are all free founds an aggregate with them
//   (in row order); a point left over joins the aggregate of its strongest neighbour. A
//   neighbour j of i is strong when |a_ij| >= StrongCoupling * max_k |a_ik| (k != i).
// - The coarse matrix is the Galerkin product P^T A P, with P the 0/1 matrix of the
//   aggregates (a sum of entries, no sparse matrix product).
// - Coarsening stops at CoarsestSize unknowns (a dense LU there) or where an aggregate step
//   would keep more than 90% of the unknowns; such a stalled level of more than 4 CoarsestSize
//   unknowns is not factored densely: info() is NumericalIssue, and the caller solves without
//   this preconditioner (the parameterization falls back to SparseLU).
// - The cycle: a forward Gauss-Seidel sweep, the coarse correction scaled by
//   CorrectionScale (plain aggregation's coarse correction is too small; a fixed scale is the
//   usual remedy), a backward sweep. A V-cycle on the finest level, a W-cycle below it.
// The cycle is a fixed linear operator, which BiCGSTAB requires of a preconditioner.
//
// Eigen's preconditioner interface: compute (or analyzePattern + factorize), info, solve.
// compute takes a square row-major sparse matrix with a non-zero diagonal.
#ifndef vtkMIMeshMultigrid_h
#define vtkMIMeshMultigrid_h

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <vector>

namespace mimesh
{
namespace solve
{
class AggregationMultigrid
{
public:
  using StorageIndex = int;
  enum
  {
    ColsAtCompileTime = Eigen::Dynamic,
    MaxColsAtCompileTime = Eigen::Dynamic
  };

  static constexpr double StrongCoupling = 0.25;
  static constexpr double CorrectionScale = 1.4;
  static constexpr int CoarsestSize = 150;

  template <typename MatrixType>
  AggregationMultigrid& analyzePattern(const MatrixType&)
  {
    return *this;
  }
  template <typename MatrixType>
  AggregationMultigrid& factorize(const MatrixType& matrix)
  {
    return this->compute(matrix);
  }
  template <typename MatrixType>
  AggregationMultigrid& compute(const MatrixType& matrix)
  {
    const Eigen::SparseMatrix<double, Eigen::RowMajor, int> rows = matrix; // compressed
    this->Setup(
      static_cast<int>(rows.rows()), rows.outerIndexPtr(), rows.innerIndexPtr(), rows.valuePtr());
    return *this;
  }
  Eigen::ComputationInfo info() const { return this->Info; }

  /// One cycle applied to `b`, from a zero start.
  template <typename Rhs>
  Eigen::VectorXd solve(const Rhs& b) const
  {
    const Eigen::VectorXd rhs = b;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rhs.size());
    if (!this->Levels.empty())
    {
      this->Cycle(0, rhs.data(), x.data());
    }
    return x;
  }

  /// Levels of the hierarchy, the coarsest (dense) one included.
  int GetNumberOfLevels() const { return static_cast<int>(this->Levels.size()); }

private:
  struct Level
  {
    int Size = 0;
    std::vector<int> Start; // CSR, the diagonal included
    std::vector<int> Column;
    std::vector<double> Value;
    std::vector<double> InverseDiagonal;
    std::vector<int> Aggregate; // each point's coarse unknown; empty on the coarsest level
    // Work vectors of a cycle on this level (its right side, solution, residual).
    mutable std::vector<double> B, X, R;
  };

  void Setup(int n, const int* start, const int* column, const double* value);
  void Cycle(size_t level, const double* b, double* x) const;
  void Sweep(const Level& level, const double* b, double* x, bool forward) const;

  std::vector<Level> Levels;
  Eigen::PartialPivLU<Eigen::MatrixXd> Coarsest;
  Eigen::ComputationInfo Info = Eigen::Success;
};
}
}

#endif
