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
// compute takes a square row-major sparse matrix with a non-zero diagonal. It is also a
// mimesh::solve::Preconditioner (vtkMIMeshBiCGSTAB.h): Apply cycles two right sides at once,
// interleaved on every level, each as solve would.
#ifndef vtkMIMeshMultigrid_h
#define vtkMIMeshMultigrid_h

#include "vtkMIMeshBiCGSTAB.h" // for Preconditioner

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <vector>

namespace mimesh
{
namespace solve
{
class AggregationMultigrid : public Preconditioner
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
    const double* in[1] = { rhs.data() };
    double* out[1] = { x.data() };
    this->Apply(1, in, out);
    return x;
  }

  /// One cycle applied to each of `count` (1 or 2) right sides b[c] from a zero start, into
  /// x[c], in one pass over each level (vtkMIMeshBiCGSTAB.h); each the same as solve(b[c]).
  void Apply(int count, const double* const* b, double* const* x) const override;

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
    // Work vectors of a cycle on this level, room for two right sides interleaved (entry
    // i * N + c of side c of N): its right side and solution (the finest level's: Apply's
    // input and output for two sides).
    mutable std::vector<double> B, X;
  };

  void Setup(int n, const int* start, const int* column, const double* value);
  // A cycle and a Gauss-Seidel sweep on N right sides interleaved.
  template <int N>
  void Cycle(size_t level, const double* b, double* x) const;
  template <int N>
  void Sweep(const Level& level, const double* b, double* x, bool forward) const;

  std::vector<Level> Levels;
  Eigen::PartialPivLU<Eigen::MatrixXd> Coarsest;
  Eigen::ComputationInfo Info = Eigen::Success;
};
}
}

#endif
