#include "vtkMIMeshMultigrid.h"

#include <algorithm>
#include <cmath>

namespace mimesh
{
namespace solve
{
void AggregationMultigrid::Setup(int n, const int* start, const int* column, const double* value)
{
  this->Levels.clear();
  this->Info = Eigen::Success;
  Level first;
  first.Size = n;
  first.Start.assign(start, start + n + 1);
  first.Column.assign(column, column + start[n]);
  first.Value.assign(value, value + start[n]);
  this->Levels.push_back(std::move(first));
  while (true)
  {
    Level& fine = this->Levels.back();
    const int m = fine.Size;
    fine.InverseDiagonal.assign(m, 0.0);
    for (int i = 0; i < m; ++i)
    {
      for (int k = fine.Start[i]; k < fine.Start[i + 1]; ++k)
      {
        if (fine.Column[k] == i)
        {
          fine.InverseDiagonal[i] += fine.Value[k];
        }
      }
      if (!(fine.InverseDiagonal[i] != 0.0) || !std::isfinite(fine.InverseDiagonal[i]))
      {
        this->Info = Eigen::NumericalIssue;
        return;
      }
      fine.InverseDiagonal[i] = 1.0 / fine.InverseDiagonal[i];
    }
    fine.B.assign(2 * static_cast<size_t>(m), 0.0);
    fine.X.assign(2 * static_cast<size_t>(m), 0.0);
    if (m <= CoarsestSize)
    {
      break;
    }

    // Aggregates over the strong couplings.
    auto strong = [&](int i, int k, double largest)
    { return fine.Column[k] != i && std::abs(fine.Value[k]) >= StrongCoupling * largest; };
    std::vector<double> largest(m, 0.0);
    for (int i = 0; i < m; ++i)
    {
      for (int k = fine.Start[i]; k < fine.Start[i + 1]; ++k)
      {
        if (fine.Column[k] != i)
        {
          largest[i] = std::max(largest[i], std::abs(fine.Value[k]));
        }
      }
    }
    std::vector<int>& aggregate = fine.Aggregate;
    aggregate.assign(m, -1);
    int count = 0;
    for (int i = 0; i < m; ++i)
    {
      bool free = aggregate[i] < 0;
      for (int k = fine.Start[i]; free && k < fine.Start[i + 1]; ++k)
      {
        free = !strong(i, k, largest[i]) || aggregate[fine.Column[k]] < 0;
      }
      if (!free)
      {
        continue;
      }
      aggregate[i] = count;
      for (int k = fine.Start[i]; k < fine.Start[i + 1]; ++k)
      {
        if (strong(i, k, largest[i]))
        {
          aggregate[fine.Column[k]] = count;
        }
      }
      ++count;
    }
    const std::vector<int> founded = aggregate;
    for (int i = 0; i < m; ++i)
    {
      if (aggregate[i] >= 0)
      {
        continue;
      }
      double best = -1.0;
      for (int k = fine.Start[i]; k < fine.Start[i + 1]; ++k)
      {
        const int j = fine.Column[k];
        if (j != i && founded[j] >= 0 && std::abs(fine.Value[k]) > best)
        {
          best = std::abs(fine.Value[k]);
          aggregate[i] = founded[j];
        }
      }
      if (aggregate[i] < 0)
      {
        aggregate[i] = count++;
      }
    }
    if (count > 0.9 * m)
    {
      // Coarsening stalls (few strong couplings): a small level is solved densely; a large
      // one is refused rather than factored densely, and the caller solves another way.
      aggregate.clear();
      if (m > 4 * CoarsestSize)
      {
        this->Levels.clear();
        this->Info = Eigen::NumericalIssue;
        return;
      }
      break;
    }

    // The Galerkin product P^T A P: the sum of the entries between two aggregates.
    std::vector<int> first(count + 1, 0), members(m);
    for (int i = 0; i < m; ++i)
    {
      ++first[aggregate[i] + 1];
    }
    for (int a = 0; a < count; ++a)
    {
      first[a + 1] += first[a];
    }
    {
      std::vector<int> at(first.begin(), first.end() - 1);
      for (int i = 0; i < m; ++i)
      {
        members[at[aggregate[i]]++] = i;
      }
    }
    Level coarse;
    coarse.Size = count;
    coarse.Start.assign(1, 0);
    std::vector<int> position(count, -1);
    for (int a = 0; a < count; ++a)
    {
      const int rowStart = static_cast<int>(coarse.Column.size());
      for (int p = first[a]; p < first[a + 1]; ++p)
      {
        const int i = members[p];
        for (int k = fine.Start[i]; k < fine.Start[i + 1]; ++k)
        {
          const int b = aggregate[fine.Column[k]];
          if (position[b] < 0)
          {
            position[b] = static_cast<int>(coarse.Column.size());
            coarse.Column.push_back(b);
            coarse.Value.push_back(0.0);
          }
          coarse.Value[position[b]] += fine.Value[k];
        }
      }
      for (size_t k = rowStart; k < coarse.Column.size(); ++k)
      {
        position[coarse.Column[k]] = -1;
      }
      coarse.Start.push_back(static_cast<int>(coarse.Column.size()));
    }
    this->Levels.push_back(std::move(coarse));
  }

  const Level& last = this->Levels.back();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(last.Size, last.Size);
  for (int i = 0; i < last.Size; ++i)
  {
    for (int k = last.Start[i]; k < last.Start[i + 1]; ++k)
    {
      dense(i, last.Column[k]) += last.Value[k];
    }
  }
  this->Coarsest.compute(dense);
}

namespace
{
// Row i's residual b - A x for N right sides interleaved (entry i * N + c of side c), into r:
// the Gauss-Seidel sweep's and the restriction's, summed in the row's order.
template <int N>
inline void RowResidual(const std::vector<int>& start, const std::vector<int>& column,
  const std::vector<double>& value, int i, const double* b, const double* x, double r[N])
{
  for (int c = 0; c < N; ++c)
  {
    r[c] = b[i * N + c];
  }
  for (int k = start[i]; k < start[i + 1]; ++k)
  {
    const double a = value[k];
    const int j = column[k] * N;
    for (int c = 0; c < N; ++c)
    {
      r[c] -= a * x[j + c];
    }
  }
}
}

template <int N>
void AggregationMultigrid::Sweep(const Level& level, const double* b, double* x, bool forward) const
{
  const int n = level.Size;
  for (int s = 0; s < n; ++s)
  {
    const int i = forward ? s : n - 1 - s;
    double r[N];
    RowResidual<N>(level.Start, level.Column, level.Value, i, b, x, r);
    for (int c = 0; c < N; ++c)
    {
      x[i * N + c] += r[c] * level.InverseDiagonal[i];
    }
  }
}

template <int N>
void AggregationMultigrid::Cycle(size_t l, const double* b, double* x) const
{
  const Level& level = this->Levels[l];
  if (level.Aggregate.empty())
  {
    if (N == 1)
    {
      Eigen::Map<Eigen::VectorXd>(x, level.Size) =
        this->Coarsest.solve(Eigen::Map<const Eigen::VectorXd>(b, level.Size));
      return;
    }
    Eigen::VectorXd side(level.Size), solution;
    for (int c = 0; c < N; ++c)
    {
      for (int i = 0; i < level.Size; ++i)
      {
        side[i] = b[i * N + c];
      }
      solution = this->Coarsest.solve(side);
      for (int i = 0; i < level.Size; ++i)
      {
        x[i * N + c] = solution[i];
      }
    }
    return;
  }
  const Level& coarse = this->Levels[l + 1];
  const size_t coarseSize = static_cast<size_t>(coarse.Size) * N;
  for (int repeat = 0; repeat < (l == 0 ? 1 : 2); ++repeat)
  {
    this->Sweep<N>(level, b, x, true);
    std::fill(coarse.B.begin(), coarse.B.begin() + coarseSize, 0.0);
    for (int i = 0; i < level.Size; ++i)
    {
      double r[N];
      RowResidual<N>(level.Start, level.Column, level.Value, i, b, x, r);
      for (int c = 0; c < N; ++c)
      {
        coarse.B[level.Aggregate[i] * N + c] += r[c];
      }
    }
    std::fill(coarse.X.begin(), coarse.X.begin() + coarseSize, 0.0);
    this->Cycle<N>(l + 1, coarse.B.data(), coarse.X.data());
    for (int i = 0; i < level.Size; ++i)
    {
      for (int c = 0; c < N; ++c)
      {
        x[i * N + c] += CorrectionScale * coarse.X[level.Aggregate[i] * N + c];
      }
    }
    this->Sweep<N>(level, b, x, false);
  }
}

void AggregationMultigrid::Apply(int count, const double* const* b, double* const* x) const
{
  const int n = this->Levels.empty() ? 0 : this->Levels.front().Size;
  if (count == 1)
  {
    std::fill(x[0], x[0] + n, 0.0);
    if (n > 0)
    {
      this->Cycle<1>(0, b[0], x[0]);
    }
    return;
  }
  if (this->Levels.empty())
  {
    return;
  }
  // The finest level's work vectors hold the two sides interleaved: a cycle uses a level's
  // vectors only as the coarse side of the level above, so the finest level's are free.
  const Level& fine = this->Levels.front();
  std::fill(fine.X.begin(), fine.X.end(), 0.0);
  for (int i = 0; i < n; ++i)
  {
    fine.B[2 * i] = b[0][i];
    fine.B[2 * i + 1] = b[1][i];
  }
  this->Cycle<2>(0, fine.B.data(), fine.X.data());
  for (int i = 0; i < n; ++i)
  {
    x[0][i] = fine.X[2 * i];
    x[1][i] = fine.X[2 * i + 1];
  }
}
}
}
