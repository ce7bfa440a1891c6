#include "vtkMIMeshBiCGSTAB.h"

#include <cmath>
#include <limits>

namespace mimesh
{
namespace solve
{
namespace
{
// out[c] = matrix * in[c] for N (1 or 2) vectors in one pass over the matrix, each entry as
// Eigen's row-major product sums it (from 0, in the row's order, then added to a zeroed
// result).
template <int N>
void MultiplyEach(const RowMatrix& matrix, const double* const* in, double* const* out)
{
  const int n = static_cast<int>(matrix.rows());
  const int* start = matrix.outerIndexPtr();
  const int* column = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
  for (int i = 0; i < n; ++i)
  {
    double sum[N] = {};
    for (int k = start[i]; k < start[i + 1]; ++k)
    {
      for (int c = 0; c < N; ++c)
      {
        sum[c] += value[k] * in[c][column[k]];
      }
    }
    for (int c = 0; c < N; ++c)
    {
      out[c][i] = 0.0 + sum[c];
    }
  }
}

void Multiply(const RowMatrix& matrix, int count, const double* const* in, double* const* out)
{
  if (count == 2)
  {
    MultiplyEach<2>(matrix, in, out);
  }
  else
  {
    MultiplyEach<1>(matrix, in, out);
  }
}

// One column's state: Eigen's internal::bicgstab's variables.
struct Column
{
  Eigen::VectorXd R, R0, V, P, Y, Z, S, T;
  double R0SquaredNorm = 0.0, RhsSquaredNorm = 0.0, Tolerance2 = 0.0;
  double Rho = 1.0, Alpha = 1.0, W = 1.0;
  Eigen::Index Iteration = 0, Restarts = 0;
  bool Done = false, Converged = true;
};
}

//------------------------------------------------------------------------------
void JacobiPreconditioner::Compute(const RowMatrix& matrix)
{
  const int n = static_cast<int>(matrix.rows());
  this->InverseDiagonal.assign(n, 1.0);
  for (int i = 0; i < n; ++i)
  {
    for (RowMatrix::InnerIterator it(matrix, i); it; ++it)
    {
      if (it.index() == i)
      {
        if (it.value() != 0.0)
        {
          this->InverseDiagonal[i] = 1.0 / it.value();
        }
        break;
      }
    }
  }
}

void JacobiPreconditioner::Apply(int count, const double* const* b, double* const* x) const
{
  const size_t n = this->InverseDiagonal.size();
  for (int c = 0; c < count; ++c)
  {
    for (size_t i = 0; i < n; ++i)
    {
      x[c][i] = this->InverseDiagonal[i] * b[c][i];
    }
  }
}

//------------------------------------------------------------------------------
Eigen::ComputationInfo BiCGSTAB(const RowMatrix& matrix, const Preconditioner& preconditioner,
  const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, double tolerance, Eigen::Index maxIterations)
{
  const Eigen::Index n = matrix.cols();
  const int K = static_cast<int>(rhs.cols());
  if (maxIterations < 0)
  {
    maxIterations = 2 * n;
  }
  const double eps2 =
    std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  Column columns[2];
  bool converged = true;
  for (int first = 0; first < K; first += 2)
  {
    const int count = std::min(2, K - first);
    for (int c = 0; c < count; ++c)
    {
      Column& s = columns[c];
      s = Column();
      s.R = rhs.col(first + c) - matrix * x.col(first + c);
      s.R0 = s.R;
      s.R0SquaredNorm = s.R0.squaredNorm();
      s.RhsSquaredNorm = rhs.col(first + c).squaredNorm();
      if (s.RhsSquaredNorm == 0)
      {
        x.col(first + c).setZero();
        s.Done = true;
        continue;
      }
      s.V = Eigen::VectorXd::Zero(n);
      s.P = Eigen::VectorXd::Zero(n);
      s.Y.resize(n);
      s.Z.resize(n);
      s.S.resize(n);
      s.T.resize(n);
      s.Tolerance2 = tolerance * tolerance * s.RhsSquaredNorm;
    }
    for (;;)
    {
      // The columns still iterating (Eigen's loop condition, per column).
      int active[2], m = 0;
      for (int c = 0; c < count; ++c)
      {
        Column& s = columns[c];
        if (!s.Done && !(s.R.squaredNorm() > s.Tolerance2 && s.Iteration < maxIterations))
        {
          s.Done = true;
          s.Converged = std::sqrt(s.R.squaredNorm() / s.RhsSquaredNorm) <= tolerance;
        }
        if (!s.Done)
        {
          active[m++] = c;
        }
      }
      if (m == 0)
      {
        break;
      }
      const double* in[2];
      double* out[2];
      for (int a = 0; a < m; ++a)
      {
        Column& s = columns[active[a]];
        const double rhoOld = s.Rho;
        s.Rho = s.R0.dot(s.R);
        if (std::abs(s.Rho) < eps2 * s.R0SquaredNorm)
        {
          // The residual became too orthogonal to r0: restart with a new r0.
          s.R = rhs.col(first + active[a]) - matrix * x.col(first + active[a]);
          s.R0 = s.R;
          s.Rho = s.R0SquaredNorm = s.R.squaredNorm();
          if (s.Restarts++ == 0)
          {
            s.Iteration = 0;
          }
        }
        const double beta = (s.Rho / rhoOld) * (s.Alpha / s.W);
        s.P = s.R + beta * (s.P - s.W * s.V);
        in[a] = s.P.data();
        out[a] = s.Y.data();
      }
      preconditioner.Apply(m, in, out);
      for (int a = 0; a < m; ++a)
      {
        in[a] = columns[active[a]].Y.data();
        out[a] = columns[active[a]].V.data();
      }
      Multiply(matrix, m, in, out);
      for (int a = 0; a < m; ++a)
      {
        Column& s = columns[active[a]];
        s.Alpha = s.Rho / s.R0.dot(s.V);
        s.S = s.R - s.Alpha * s.V;
        in[a] = s.S.data();
        out[a] = s.Z.data();
      }
      preconditioner.Apply(m, in, out);
      for (int a = 0; a < m; ++a)
      {
        in[a] = columns[active[a]].Z.data();
        out[a] = columns[active[a]].T.data();
      }
      Multiply(matrix, m, in, out);
      for (int a = 0; a < m; ++a)
      {
        Column& s = columns[active[a]];
        const double tmp = s.T.squaredNorm();
        s.W = tmp > 0.0 ? s.T.dot(s.S) / tmp : 0.0;
        x.col(first + active[a]) += s.Alpha * s.Y + s.W * s.Z;
        s.R = s.S - s.W * s.T;
        ++s.Iteration;
      }
    }
    for (int c = 0; c < count; ++c)
    {
      converged = converged && columns[c].Converged;
    }
  }
  return converged ? Eigen::Success : Eigen::NoConvergence;
}
}
}
