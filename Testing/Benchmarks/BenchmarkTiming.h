// What the benchmarks that time a filter's executions share: wall time of a call, the best
// and the median of a series, and a filter that times its own RequestData (wall time, and the
// process's CPU time over all its threads, which a busy machine inflates less).
#ifndef BenchmarkTiming_h
#define BenchmarkTiming_h

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <vector>

class vtkInformation;
class vtkInformationVector;

namespace mimesh_benchmark
{
inline double Seconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The fastest of the runs: the machine is shared, and what others do only adds time.
inline double Best(const std::vector<double>& v)
{
  return *std::min_element(v.begin(), v.end());
}

inline double Median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// A filter that times its own RequestData: the work of the execution, without the pipeline's
// requests around it, measured alike for every filter compared.
template <class Filter>
class Timed : public Filter
{
public:
  static Timed* New()
  {
    auto* f = new Timed;
    f->InitializeObjectBase();
    return f;
  }
  std::vector<double> Times;
  std::vector<double> CpuTimes;

protected:
  int RequestData(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    int status = 0;
    const std::clock_t cpu = std::clock();
    this->Times.push_back(Seconds([&] { status = Filter::RequestData(request, in, out); }));
    this->CpuTimes.push_back(double(std::clock() - cpu) / CLOCKS_PER_SEC);
    return status;
  }
};
}

#endif
