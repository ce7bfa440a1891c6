// Scanned-size inputs (issue 16, item 7): cow, bull and triceratops Loop-subdivided 0 to 3
// times (4^s times the faces), and once more with the bull subdivided 4 times (over 3M faces
// on one input), each built to M5 by `mimesh build` as a child process on two threads. Prints
// per point the input faces, the build's wall time and peak memory (medians over the runs),
// and the parameterization's seconds per input against its cut mesh's triangles with the
// fitted exponent; draws both curves on log-log axes (scale_time.png, scale_memory.png). From
// s = 2 on it also compares the landmark check's coarse graph with the edge graph.
//
//   build/bin/mimesh_benchmark_scale [DIR] [RUNS] [LAST]
//
// DIR (default: a fresh directory under /tmp) receives the subdivided meshes, their base-mesh
// files and the plots; RUNS (default 3) builds per point; LAST (default 4) the last point
// (0-3: all three inputs subdivided that often; 4: the bull once more).
#include "BenchmarkTiming.h"

#include "vtkDoubleArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkMIMeshBaseMeshReader.h"
#include "vtkMIMeshChartImage.h"
#include "vtkMIMeshCheckLandmarks.h"
#include "vtkMIMeshOFFReader.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace
{
const char* const Names[3] = { "cow", "bull", "triceratops" };

struct Run
{
  double Seconds = 0.0;
  double PeakMB = 0.0;
  nlohmann::json Report;
};

// `mimesh build BASE --level 5 --threads 2 --json`: wall time, peak resident memory, report.
bool Build(const std::string& base, const std::string& dir, Run& run)
{
  const std::string out = dir + "/scale.mimesh", report = dir + "/scale.json";
  std::vector<std::string> args = { MIMESH_CLI, "build", base, "--level", "5", "--threads", "2",
    "--json", "-o", out };
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, report.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  int status = 0;
  rusage usage{};
  const double seconds = mimesh_benchmark::Seconds(
    [&]
    {
      if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0)
      {
        wait4(pid, &status, 0, &usage);
      }
    });
  posix_spawn_file_actions_destroy(&actions);
  if (pid == 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "%s build %s failed\n", MIMESH_CLI, base.c_str());
    return false;
  }
  run.Seconds = seconds;
  run.PeakMB = usage.ru_maxrss / 1024.0;
  std::ifstream in(report);
  run.Report = nlohmann::json::parse(in, nullptr, false);
  return !run.Report.is_discarded();
}

vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* mesh, int times)
{
  if (times == 0)
  {
    return mesh;
  }
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputData(mesh);
  loop->SetNumberOfSubdivisions(times);
  loop->Update();
  return loop->GetOutput();
}

// The landmark check's surface distances on the coarse graph it uses for inputs of more than
// 50,000 vertices, against the edge graph's (MaximumGraphVertices past every input): the
// ratios' median, 90th percentile and maximum over all pairs and inputs, and both checks'
// times.
void CompareCoarseGraph(const std::string& baseFile, const std::vector<vtkPolyData*>& inputs)
{
  vtkNew<vtkMIMeshBaseMeshReader> reader;
  reader->SetFileName(baseFile.c_str());
  reader->CheckLandmarksOff();
  reader->Update();
  vtkPolyData* base = reader->GetOutput();
  vtkNew<vtkMIMeshCheckLandmarks> exact, coarse;
  double seconds[2] = { 0.0, 0.0 };
  int i = 0;
  for (vtkMIMeshCheckLandmarks* check : { exact.Get(), coarse.Get() })
  {
    check->SetInputData(0, base);
    for (vtkPolyData* mesh : inputs)
    {
      check->AddInputData(1, mesh);
    }
    check->SetMaximumGraphVertices(check == exact.Get() ? VTK_ID_MAX : 50000);
    seconds[i++] = mimesh_benchmark::Seconds([&] { check->Update(); });
  }
  std::vector<double> ratios;
  const vtkIdType V = base->GetNumberOfPoints();
  for (int k = 0; k < static_cast<int>(inputs.size()); ++k)
  {
    for (vtkIdType a = 0; a < V; ++a)
    {
      for (vtkIdType b = a + 1; b < V; ++b)
      {
        const double e = exact->GetSurfaceDistance(k, a, b);
        if (e > 0.0)
        {
          ratios.push_back(coarse->GetSurfaceDistance(k, a, b) / e);
        }
      }
    }
  }
  if (ratios.empty())
  {
    return;
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("    landmark check: coarse / exact distance median %.3f, 90th percentile %.3f, max "
              "%.3f; %.2f s against %.2f s\n",
    ratios[ratios.size() / 2], ratios[ratios.size() * 9 / 10], ratios.back(), seconds[1],
    seconds[0]);
}

void Plot(const std::string& file, const char* title, const char* y,
  const std::vector<double>& faces, const std::vector<double>& values, const char* name)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, v, reference;
  x->SetName("input faces");
  v->SetName(name);
  reference->SetName("n log n, through the last point");
  for (size_t i = 0; i < faces.size(); ++i)
  {
    x->InsertNextValue(faces[i]);
    v->InsertNextValue(values[i]);
    reference->InsertNextValue(
      values.back() * faces[i] * std::log(faces[i]) / (faces.back() * std::log(faces.back())));
  }
  table->AddColumn(x);
  table->AddColumn(v);
  table->AddColumn(reference);
  vtkNew<vtkMIMeshChartImage> chart;
  chart->SetInputData(table);
  chart->SetXColumn("input faces");
  chart->SetTitle(title);
  chart->SetXTitle("input faces (all inputs)");
  chart->SetYTitle(y);
  chart->LogXOn();
  chart->LogYOn();
  vtkNew<vtkMIMeshPNGWriter> png;
  png->SetInputConnection(chart->GetOutputPort());
  png->SetFileName(file.c_str());
  if (!png->Write())
  {
    std::fprintf(stderr, "could not write %s\n", file.c_str());
  }
}
}

int main(int argc, char* argv[])
{
  std::string dir = argc > 1 ? argv[1] : "";
  const int runs = std::max(1, argc > 2 ? std::atoi(argv[2]) : 3);
  const int last = std::clamp(argc > 3 ? std::atoi(argv[3]) : 4, 0, 4);
  if (dir.empty())
  {
    char name[] = "/tmp/mimesh_scale_XXXXXX";
    dir = mkdtemp(name) ? name : "/tmp";
  }
  std::filesystem::create_directories(dir);
  std::ifstream baseFile(MIMESH_DATA_DIR "/quadrupeds.json");
  const nlohmann::json base = nlohmann::json::parse(baseFile, nullptr, false);
  if (base.is_discarded())
  {
    std::fprintf(stderr, "cannot read %s\n", MIMESH_DATA_DIR "/quadrupeds.json");
    return 1;
  }
  std::array<vtkSmartPointer<vtkPolyData>, 3> meshes;
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkMIMeshOFFReader> reader;
    reader->SetFileName((std::string(MIMESH_MESH_DIR) + "/" + Names[k] + ".off").c_str());
    reader->Update();
    meshes[k] = reader->GetOutput();
  }

  std::printf("Data/quadrupeds.json's 52 landmarks on cow, bull and triceratops, each Loop-"
              "subdivided s times (Loop keeps the vertex ids), built to M5 on two threads;\n"
              "medians of %d runs; files in %s\n\n",
    runs, dir.c_str());
  std::printf("%-18s %12s %10s %10s %16s\n", "point (s per input)", "input faces", "build s",
    "peak MB", "parameterize s");
  std::vector<double> faces, seconds, peaks;
  std::vector<std::pair<double, double>> patchTimes; // (cut mesh triangles, seconds), per input
  for (int point = 0; point <= last; ++point)
  {
    const std::array<int, 3> times =
      point < 4 ? std::array<int, 3>{ point, point, point } : std::array<int, 3>{ 3, 4, 3 };
    nlohmann::json file = base;
    double total = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const std::string name = dir + "/" + Names[k] + "_loop" + std::to_string(times[k]) + ".off";
      vtkSmartPointer<vtkPolyData> mesh = Subdivide(meshes[k], times[k]);
      total += static_cast<double>(mesh->GetNumberOfPolys());
      if (!std::filesystem::exists(name))
      {
        vtkNew<vtkMIMeshPolyDataWriter> writer;
        writer->SetInputData(mesh);
        writer->SetFileName(name.c_str());
        if (!writer->Write())
        {
          return 1;
        }
      }
      file["inputs"][k] = name;
    }
    const std::string baseName = dir + "/point" + std::to_string(point) + ".json";
    std::ofstream(baseName) << file.dump(2) << "\n";
    std::vector<double> s, m, p;
    for (int r = 0; r < runs; ++r)
    {
      Run run;
      if (!Build(baseName, dir, run))
      {
        return 1;
      }
      s.push_back(run.Seconds);
      m.push_back(run.PeakMB);
      double parameterize = 0.0;
      for (const auto& input : run.Report["inputs"])
      {
        const double t = input["seconds"]["parameterize"].get<double>();
        parameterize += t;
        if (r == 0)
        {
          patchTimes.emplace_back(input["cut_mesh_triangles"].get<double>(), t);
        }
      }
      p.push_back(parameterize);
    }
    char label[32];
    std::snprintf(label, sizeof(label), "%d, %d, %d", times[0], times[1], times[2]);
    std::printf("%-18s %12.0f %10.2f %10.0f %16.2f\n", label, total, mimesh_benchmark::Median(s),
      mimesh_benchmark::Median(m), mimesh_benchmark::Median(p));
    std::fflush(stdout);
    if (point >= 2)
    {
      std::vector<vtkSmartPointer<vtkPolyData>> subdivided;
      std::vector<vtkPolyData*> raw;
      for (int k = 0; k < 3; ++k)
      {
        subdivided.push_back(Subdivide(meshes[k], times[k]));
        raw.push_back(subdivided.back());
      }
      CompareCoarseGraph(baseName, raw);
    }
    faces.push_back(total);
    seconds.push_back(mimesh_benchmark::Median(s));
    peaks.push_back(mimesh_benchmark::Median(m));
  }

  // The parameterization's growth: log(seconds) against log(triangles), least squares over
  // the inputs of at least 10k triangles (below, fixed costs dominate).
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int n = 0;
  std::printf("\nparameterization per input (first run): cut mesh triangles, seconds\n");
  for (const auto& [triangles, t] : patchTimes)
  {
    std::printf("  %10.0f %8.3f\n", triangles, t);
    if (triangles >= 1e4 && t > 0.0)
    {
      sx += std::log(triangles);
      sy += std::log(t);
      sxx += std::log(triangles) * std::log(triangles);
      sxy += std::log(triangles) * std::log(t);
      ++n;
    }
  }
  if (n >= 2)
  {
    std::printf("parameterization time grows like triangles^%.2f (inputs of 10k triangles and "
                "more)\n",
      (n * sxy - sx * sy) / (n * sxx - sx * sx));
  }
  Plot(dir + "/scale_time.png", "Build to M5, two threads", "seconds", faces, seconds,
    "build seconds");
  Plot(dir + "/scale_memory.png", "Build to M5, peak memory", "MB", faces, peaks, "peak MB");
  std::printf("plots: %s/scale_time.png, %s/scale_memory.png\n", dir.c_str(), dir.c_str());
  return 0;
}
