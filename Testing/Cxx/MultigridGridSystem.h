// The grid systems of TestMultigrid and mimesh_benchmark_parameterize: the shape of eq. (1)
// on a triangulated n x n grid, every point a convex combination of its six neighbours with
// random weights, the points outside the grid fixed (on the right side).
#ifndef MultigridGridSystem_h
#define MultigridGridSystem_h

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <random>
#include <vector>

namespace mimesh_test
{
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct GridSystem
{
  RowMatrix A;
  Eigen::MatrixXd B;
};

// `anisotropy` multiplies the weights along one grid direction (as stretch reduction does).
inline GridSystem MakeGridSystem(int n, double anisotropy, unsigned seed = 1)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.5, 1.5);
  const int di[6] = { 1, -1, 0, 0, 1, -1 }, dj[6] = { 0, 0, 1, -1, 1, -1 };
  std::vector<Eigen::Triplet<double>> entries;
  GridSystem s{ RowMatrix(n * n, n * n), Eigen::MatrixXd::Zero(n * n, 2) };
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
}

#endif
