// mimesh check and render: the commands on meshes (render also draws .mimesh files, through
// a vtkMIMeshPipeline: one extract per file feeding one blend per weight vector).
#include "mimeshCommandLine.h"

#include "vtkCallbackCommand.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshCheck.h"
#include "vtkMIMeshPipeline.h"
#include "vtkMIMeshSuggestLandmarks.h"
#include "vtkNew.h"

#if MIMESH_CLI_RENDERING
#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageAppend.h"
#include "vtkImageConstantPad.h"
#include "vtkImageData.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshImageReader.h"
#include "vtkMIMeshImageWriter.h"
#include "vtkMIMeshNormalMapBlend.h"
#include "vtkMIMeshOffscreenRenderWindow.h"
#include "vtkMIMeshPNGWriter.h"
#include "vtkMIMeshRenderImage.h"
#include "vtkMIMeshSurfaceDistance.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace mimesh_cli
{
namespace
{
struct CheckOptions
{
  std::vector<std::string> meshes;
  bool json = false;
};

int RunCheck(const CheckOptions& options)
{
  int status = 0;
  nlohmann::json results = nlohmann::json::array();
  for (const auto& file : options.meshes)
  {
    vtkNew<vtkMIMeshReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkMIMeshCheck> check;
    check->RequireMorphableOff(); // report every mesh; the exit status says which failed
    check->SetMeshName(file.c_str());
    check->SetInputConnection(reader->GetOutputPort());
    vtkNew<vtkCallbackCommand> quiet; // the report line below carries the warnings
    check->AddObserver(vtkCommand::WarningEvent, quiet);
    check->Update();
    nlohmann::json entry = { { "file", file } };
    if (!reader->GetLastError().empty())
    {
      status = 1;
      entry["ok"] = false;
      entry["error"] = reader->GetLastError();
    }
    else
    {
      const auto& r = check->GetResult();
      const bool ok = r.IsMorphable();
      status = ok ? status : 1;
      entry["ok"] = ok;
      entry["report"] = check->GetReport();
      entry["vertices"] = r.Points;
      entry["triangles"] = r.Faces;
      entry["non_triangles"] = r.NonTriangles;
      entry["boundary_edges"] = r.BoundaryEdges;
      entry["boundary_loops"] = r.BoundaryLoops;
      entry["non_manifold_edges"] = r.NonManifoldEdges;
      entry["non_manifold_vertices"] = r.NonManifoldVertices;
      entry["misoriented_edges"] = r.MisorientedEdges;
      entry["components"] = r.Components;
      entry["euler_characteristic"] = r.EulerCharacteristic;
      entry["genus"] = r.Genus;
      entry["degenerate_faces"] = r.DegenerateFaces;
      entry["duplicate_vertices"] = r.DuplicatePoints;
      entry["unused_vertices"] = r.UnusedPoints;
      if (!options.json)
      {
        std::cout << check->GetReport() << "\n";
      }
    }
    results.push_back(entry);
  }
  if (options.json)
  {
    std::cout << JsonText(results) << "\n";
  }
  return status;
}

struct RenderOptions
{
  std::vector<std::string> meshes;
  std::string output;
  std::string size = "800x600";
  double azimuth = 30.0;
  double elevation = 15.0;
  int level = -1;      // for .mimesh files
  bool leaves = false; // for .mimesh files: --level leaves
  int target = 0;      // for .mimesh files
  std::string weights; // for .mimesh files: "w1,...,wK", several separated by ';'
  std::string align = "similarity";
  bool edges = false;
  std::string normalMaps; // for .mimesh files: the directory of `mimesh bake`'s maps
  std::string color = "patch";
  std::vector<double> frame;  // empty, or the box xmin,xmax,ymin,ymax,zmin,zmax to frame
  std::vector<double> viewUp; // empty, or the picture's up direction
  int columns = 0;            // > 0: pictures per row of the strip
  bool json = false;
};

#if MIMESH_CLI_RENDERING
bool IsMIMeshFile(const std::string& file)
{
  return std::filesystem::path(file).extension() == ".mimesh";
}

// "w1,...,wK;w1,...,wK": one weight vector per picture; none given: one picture, no blend.
bool ParseWeightVectors(const std::string& text, std::vector<std::vector<double>>& vectors)
{
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ';');)
  {
    std::string error;
    vectors.emplace_back();
    if (!ParseWeights(item, vectors.back(), error))
    {
      std::cerr << "mimesh: error: " << error << "\n";
      return false;
    }
  }
  if (vectors.empty())
  {
    vectors.emplace_back(); // no weights: one picture
  }
  return true;
}

// The maps of `mimesh bake` for `pipeline`'s inputs in `directory` (<input stem>.png, .tga or
// .exr), one reader each; empty (the reader has said why, or the file is missing) on failure.
std::vector<vtkSmartPointer<vtkMIMeshImageReader>> NormalMapReaders(
  vtkMIMeshPipeline* pipeline, const std::string& directory)
{
  std::vector<vtkSmartPointer<vtkMIMeshImageReader>> maps;
  if (!pipeline->BuildInputsFromMIMesh())
  {
    return {};
  }
  for (int k = 0; k < pipeline->GetNumberOfInputs(); ++k)
  {
    const std::string stem =
      std::filesystem::path(pipeline->GetInputReader(k)->GetFileName()).stem().string();
    std::string file = (std::filesystem::path(directory) / (stem + ".png")).string();
    for (const char* ext : { ".tga", ".exr" })
    {
      const std::string other = (std::filesystem::path(directory) / (stem + ext)).string();
      file = std::filesystem::exists(file) || !std::filesystem::exists(other) ? file : other;
    }
    auto reader = vtkSmartPointer<vtkMIMeshImageReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    if (!reader->GetLastError().empty())
    {
      return {};
    }
    // One atlas size for the MIMesh: square maps, all of one size, as `mimesh bake` makes them.
    int dims[3], first[3];
    reader->GetOutput()->GetDimensions(dims);
    if (!maps.empty())
    {
      maps.front()->GetOutput()->GetDimensions(first);
    }
    if (dims[0] != dims[1] || (!maps.empty() && dims[0] != first[0]))
    {
      std::cerr << "mimesh: error: " << file << ": the map is " << dims[0] << " x " << dims[1]
                << " texels"
                << (dims[0] != dims[1]
                       ? ", not square: not a map baked by `mimesh bake`"
                       : ", " + std::string(maps.front()->GetFileName()) + " " +
                           std::to_string(first[0]) + " x " + std::to_string(first[1]) +
                           ": the maps of one MIMesh are of one size")
                << "\n";
      return {};
    }
    maps.push_back(reader);
  }
  return maps;
}

int RunRender(const RenderOptions& options)
{
  int width = 0, height = 0;
  if (!ParseImageSize(options.size, width, height))
  {
    std::cerr << "mimesh: error: --size '" << options.size
              << "' must be WIDTHxHEIGHT, each 1 to 8192, for example 800x600\n";
    return 2;
  }
  for (size_t i = 0; i + 1 < options.frame.size(); i += 2)
  {
    if (!(options.frame[i] < options.frame[i + 1]))
    {
      std::cerr
        << "mimesh: error: --frame: the box's "
        << "xyz"[i / 2] << " range " << options.frame[i] << ", " << options.frame[i + 1]
        << " is empty (give XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX, each minimum under its maximum)\n";
      return 2;
    }
  }
  // One picture per weight vector, side by side; a .mimesh file is drawn at --level, as
  // --target or blended with the vector's weights.
  std::vector<std::vector<double>> vectors;
  if (!ParseWeightVectors(options.weights, vectors))
  {
    return 2;
  }
  const bool blended = !vectors.front().empty();
  if (std::any_of(options.meshes.begin(), options.meshes.end(), IsMIMeshFile) &&
      options.level < 0 && !options.leaves)
  {
    std::cerr << "mimesh: error: a .mimesh file is drawn at a level: give --level\n";
    return 2;
  }
  // Each file once: a mesh's reader, or a .mimesh file's pipeline (one extract, a blend per
  // picture), shared by every picture.
  std::map<std::string, vtkSmartPointer<vtkMIMeshPipeline>> pipelines;
  std::map<std::string, vtkSmartPointer<vtkMIMeshReader>> readers;
  std::map<std::string, std::vector<vtkSmartPointer<vtkMIMeshImageReader>>> maps;
  std::vector<vtkSmartPointer<vtkMIMeshNormalMapBlend>> mapBlends;
  for (const auto& file : options.meshes)
  {
    if (IsMIMeshFile(file) && !pipelines.count(file))
    {
      auto pipeline = vtkSmartPointer<vtkMIMeshPipeline>::New();
      pipeline->SetMIMeshFileName(file);
      pipeline->GetExtract()->SetLevel(options.level);
      pipeline->GetExtract()->SetLeaves(options.leaves);
      pipeline->GetExtract()->SetTarget(options.target);
      pipeline->GetExtract()->SetAlignment(
        blended ? AlignmentFromName(options.align) : vtkMIMeshExtractLevel::ALIGN_NONE);
      pipeline->SetNumberOfBlends(static_cast<int>(vectors.size()));
      for (size_t i = 0; blended && i < vectors.size(); ++i)
      {
        pipeline->GetBlend(static_cast<int>(i))
          ->SetWeights(static_cast<int>(vectors[i].size()), vectors[i].data());
      }
      pipelines[file] = pipeline;
      if (!options.normalMaps.empty())
      {
        maps[file] = NormalMapReaders(pipeline, options.normalMaps);
        if (maps[file].empty())
        {
          return 1; // the failing stage has printed its one error
        }
        int dims[3];
        maps[file][0]->GetOutput()->GetDimensions(dims);
        pipeline->GetExtract()->AtlasCoordinatesOn();
        pipeline->GetExtract()->SetAtlasSize(dims[0]);
      }
    }
    else if (!IsMIMeshFile(file) && !readers.count(file))
    {
      readers[file] = vtkSmartPointer<vtkMIMeshReader>::New();
      readers[file]->SetFileName(file.c_str());
    }
  }
  // --color folds: each .mimesh file's level against its target input (vtkMIMeshSurfaceDistance
  // marks the folded faces), drawn instead of the extract.
  std::map<std::string, vtkSmartPointer<vtkMIMeshSurfaceDistance>> folds;
  std::vector<vtkSmartPointer<vtkMIMeshReader>> foldInputs;
  if (options.color == "folds")
  {
    if (blended)
    {
      std::cerr << "mimesh: error: --color folds draws one input's shape (--target), not a "
                   "blend: drop --weights\n";
      return 2;
    }
    for (auto& [file, pipeline] : pipelines)
    {
      if (!pipeline->UpdateFit() || !pipeline->CheckMIMeshInputs())
      {
        return 1;
      }
      const auto inputs = InputFiles(pipeline->GetMIMeshReader()->GetOutput());
      if (options.target < 0 || options.target >= static_cast<int>(inputs.size()))
      {
        std::cerr << "mimesh: error: " << file << ": --target " << options.target
                  << " is not one of its " << inputs.size() << " inputs\n";
        return 2;
      }
      auto distance = vtkSmartPointer<vtkMIMeshSurfaceDistance>::New();
      distance->SetApproximationConnection(pipeline->GetExtract()->GetOutputPort());
      foldInputs.push_back(
        ConnectReaders(distance, { inputs[static_cast<size_t>(options.target)] }, 1).front());
      folds[file] = distance;
    }
  }
  std::vector<vtkSmartPointer<vtkMIMeshRenderImage>> renders;
  vtkNew<vtkImageAppend> strip;
  for (size_t i = 0; i < vectors.size(); ++i)
  {
    auto render = vtkSmartPointer<vtkMIMeshRenderImage>::New();
    for (const auto& file : options.meshes)
    {
      vtkMIMeshPipeline* pipeline = IsMIMeshFile(file) ? pipelines[file].Get() : nullptr;
      render->AddInputConnection(!pipeline           ? readers[file]->GetOutputPort()
                                 : folds.count(file) ? folds[file]->GetOutputPort(0)
                                 : blended
                                   ? pipeline->GetBlend(static_cast<int>(i))->GetOutputPort()
                                   : pipeline->GetExtract()->GetOutputPort());
      if (pipeline && maps.count(file))
      {
        // The maps blended by the picture's weights (the target's map without weights).
        auto blend = vtkSmartPointer<vtkMIMeshNormalMapBlend>::New();
        std::vector<double> w = vectors[i];
        if (!blended)
        {
          w.assign(maps[file].size(), 0.0);
          w[std::min<size_t>(options.target, w.size() - 1)] = 1.0;
        }
        for (const auto& map : maps[file])
        {
          blend->AddInputConnection(map->GetOutputPort());
        }
        blend->SetWeights(static_cast<int>(w.size()), w.data());
        if (blended && options.align != "none")
        {
          // The maps turned as the geometry was aligned (the transforms depend on the MIMesh
          // only).
          if (!pipeline->UpdateExtract())
          {
            return 1;
          }
          blend->SetAlignment(vtkDataArray::SafeDownCast(
            pipeline->GetExtract()->GetOutput()->GetFieldData()->GetAbstractArray(
              vtkMIMeshArrayNames::Alignment())));
        }
        render->AddInputConnection(1, blend->GetOutputPort());
        mapBlends.push_back(blend);
      }
    }
    render->SetColorByPatch(options.color == "patch");
    render->SetColorByFolds(options.color == "folds");
    render->SetWidth(width);
    render->SetHeight(height);
    render->SetAzimuth(options.azimuth);
    render->SetElevation(options.elevation);
    render->SetEdgeVisibility(options.edges);
    if (options.frame.size() == 6)
    {
      render->SetFrameBounds(options.frame.data());
    }
    if (options.viewUp.size() == 3)
    {
      render->SetViewUp(options.viewUp.data());
    }
    renders.push_back(render);
  }
  // The pictures in rows of --columns (all in one row by default), the first row on top; the
  // last row is padded with the background.
  const int count = static_cast<int>(renders.size());
  const int columns = options.columns > 0 ? std::min(options.columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  vtkMIMeshRenderImage* render = renders.front();
  const int stripWidth = width * columns;
  std::vector<vtkSmartPointer<vtkAlgorithm>> rowImages;
  strip->SetAppendAxis(1);
  for (int r = rows - 1; r >= 0; --r) // VTK's image rows run bottom to top
  {
    vtkNew<vtkImageAppend> row;
    row->SetAppendAxis(0);
    for (int c = r * columns; c < std::min(count, (r + 1) * columns); ++c)
    {
      row->AddInputConnection(renders[c]->GetOutputPort());
    }
    vtkNew<vtkImageConstantPad> pad;
    pad->SetInputConnection(row->GetOutputPort());
    pad->SetOutputWholeExtent(0, stripWidth - 1, 0, height - 1, 0, 0);
    pad->SetConstant(255.0 * render->GetBackground()[0]);
    strip->AddInputConnection(pad->GetOutputPort());
    rowImages.push_back(row);
    rowImages.push_back(pad);
  }
  vtkNew<vtkMIMeshPNGWriter> writer;
  writer->SetInputConnection(count == 1 ? render->GetOutputPort() : strip->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1; // the failing stage has printed its one error
  }
  const std::string renderer = render->GetRenderWindow()->GetRendererString();
  if (options.json)
  {
    std::cout << JsonText(nlohmann::json{ { "file", options.output }, { "width", stripWidth },
                   { "height", height * rows }, { "pictures", renders.size() },
                   { "renderer", renderer } })
              << "\n";
  }
  else
  {
    std::cout << "wrote " << options.output << " (" << stripWidth << "x" << height * rows << ", "
              << renderer << ")\n";
  }
  return 0;
}
#endif
}

struct LandmarksOptions
{
  std::vector<std::string> meshes;
  std::string output;
  std::string render;
  double minProtrusion = 0.05;
  int maxTips = 12;
  double tolerance = 0.3;
  bool json = false;
};

#if MIMESH_CLI_RENDERING
// Input k with a marker at each of its tips: the landmarks green, labelled by their number,
// the unmatched tips orange, labelled by their vertex id; two views, DIR/STEM_front.png and
// DIR/STEM_back.png (through OpenImageIO). The files written, or empty after an error.
std::vector<std::string> RenderTips(const std::string& dir, const std::string& file,
  vtkMIMeshReader* reader, vtkMIMeshSuggestLandmarks* suggest, int k)
{
  vtkNew<vtkPolyData> markers;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  vtkNew<vtkStringArray> labels;
  labels->SetName("Labels");
  const auto& tips = suggest->GetTips(k);
  for (size_t i = 0; i < tips.size(); ++i)
  {
    const int landmark = suggest->GetLandmarkOfTips(k)[i];
    const vtkIdType id = points->InsertNextPoint(reader->GetOutput()->GetPoint(tips[i]));
    verts->InsertNextCell(1, &id);
    const unsigned char matched[3] = { 30, 160, 60 }, unmatched[3] = { 240, 140, 20 };
    colors->InsertNextTypedTuple(landmark >= 0 ? matched : unmatched);
    labels->InsertNextValue(
      landmark >= 0 ? std::to_string(landmark + 1) : "v" + std::to_string(tips[i]));
  }
  markers->SetPoints(points);
  markers->SetVerts(verts);
  markers->GetPointData()->AddArray(colors);
  markers->GetPointData()->AddArray(labels);
  std::vector<std::string> written;
  const std::string stem = std::filesystem::path(file).stem().string();
  for (const auto& [view, azimuth] : { std::pair<const char*, double>{ "front", 30.0 },
         std::pair<const char*, double>{ "back", 210.0 } })
  {
    vtkNew<vtkMIMeshRenderImage> image;
    image->AddInputConnection(0, reader->GetOutputPort());
    image->AddInputData(0, markers);
    image->SetColorByPatch(false);
    image->SetAzimuth(azimuth);
    vtkNew<vtkMIMeshImageWriter> writer;
    writer->SetInputConnection(image->GetOutputPort());
    const std::string name = (std::filesystem::path(dir) / (stem + "_" + view + ".png")).string();
    writer->SetFileName(name.c_str());
    if (!writer->Write())
    {
      return {};
    }
    written.push_back(name);
  }
  return written;
}

int RunLandmarks(const LandmarksOptions& options)
{
  if (options.meshes.size() > 1000)
  {
    std::cerr << "mimesh: error: landmarks takes at most 1000 mesh files, got "
              << options.meshes.size() << "\n";
    return 2;
  }
  if (OutputIsAnInput(options.output, options.meshes) ||
      (!options.render.empty() && !MakeDirectory(options.render)))
  {
    return 1;
  }
  vtkNew<vtkMIMeshSuggestLandmarks> suggest;
  suggest->SetMinimumProtrusion(options.minProtrusion);
  suggest->SetMaximumNumberOfTips(options.maxTips);
  suggest->SetTolerance(options.tolerance);
  const auto readers = ConnectReaders(suggest, options.meshes);
  {
    ProgressBar bar("landmarks", !options.json);
    bar.Watch(suggest);
    if (!suggest->GetExecutive()->Update())
    {
      return 1; // a reader or the suggestion has printed its one error
    }
  }
  vtkNew<vtkMIMeshBaseMeshWriter> writer;
  writer->LandmarksOn();
  writer->SetInputConnection(suggest->GetOutputPort());
  writer->SetFileName(options.output.c_str());
  if (!writer->Write())
  {
    return 1;
  }
  vtkPolyData* found = suggest->GetOutput();
  nlohmann::json out = { { "file", options.output }, { "landmarks", found->GetNumberOfPoints() },
    { "inputs", nlohmann::json::array() } };
  for (size_t k = 0; k < options.meshes.size(); ++k)
  {
    nlohmann::json entry = { { "file", options.meshes[k] }, { "tips", nlohmann::json::array() } };
    const auto& tips = suggest->GetTips(static_cast<int>(k));
    for (size_t i = 0; i < tips.size(); ++i)
    {
      const int landmark = suggest->GetLandmarkOfTips(static_cast<int>(k))[i];
      entry["tips"].push_back(
        { { "vertex", tips[i] }, { "protrusion", suggest->GetProtrusions(static_cast<int>(k))[i] },
          { "landmark", landmark >= 0 ? nlohmann::json("tip_" + std::to_string(landmark + 1))
                                      : nlohmann::json(nullptr) } });
    }
    if (!options.render.empty())
    {
      entry["pictures"] =
        RenderTips(options.render, options.meshes[k], readers[k], suggest, static_cast<int>(k));
      if (entry["pictures"].empty())
      {
        return 1;
      }
    }
    out["inputs"].push_back(entry);
  }
  if (options.json)
  {
    std::cout << JsonText(out) << "\n";
    return 0;
  }
  std::cout << "wrote " << options.output << " (" << found->GetNumberOfPoints()
            << " landmarks: the tips matched on every input)\n";
  for (const auto& entry : out["inputs"])
  {
    std::ostringstream line;
    line << entry["file"].get<std::string>() << ": " << entry["tips"].size() << " tips;";
    int unmatched = 0;
    for (const auto& tip : entry["tips"])
    {
      if (tip["landmark"].is_null())
      {
        line << (unmatched++ ? ", " : " not matched: vertex ") << tip["vertex"].get<vtkIdType>();
      }
    }
    std::cout << line.str() << (unmatched ? "" : " all matched") << "\n";
    for (const auto& picture : entry.value("pictures", nlohmann::json::array()))
    {
      std::cout << "  wrote " << picture.get<std::string>() << "\n";
    }
  }
  if (found->GetNumberOfPoints() < 4)
  {
    std::cerr << "mimesh: warning: " << found->GetNumberOfPoints()
              << " landmarks; a landmark file needs at least 4: add landmarks by hand (the "
                 "unmatched tips above are candidates)\n";
  }
  return 0;
}
#endif

Subcommand AddCheck(CLI::App& app)
{
  return Declare<CheckOptions>(
    app, "check",
    "Check meshes: one line each; exit status 1 if any is not a closed, manifold, connected, "
    "genus-0 triangle mesh",
    [](CLI::App* command, CheckOptions& options)
    {
      command->add_option("meshes", options.meshes, "Mesh files (.off .obj .ply .stl .vtp)")
        ->required();
      AddJsonFlag(command, options.json);
    },
    RunCheck);
}

Subcommand AddRender(CLI::App& app)
{
#if MIMESH_CLI_RENDERING
  int (*run)(const RenderOptions&) = RunRender;
#else
  int (*run)(const RenderOptions&) = nullptr;
#endif
  return Declare<RenderOptions>(
    app, "render",
    "Render meshes offscreen to a PNG (several: drawn together, e.g. a cut mesh and its curves)",
    [](CLI::App* command, RenderOptions& options)
    {
      command->add_option("meshes", options.meshes, "Mesh files")->required();
      command->add_option("-o,--output", options.output, "PNG file to write")->required();
      command->add_option("--size", options.size, "Image size WIDTHxHEIGHT")->capture_default_str();
      command->add_option("--azimuth", options.azimuth, "View azimuth in degrees")
        ->capture_default_str();
      command->add_option("--elevation", options.elevation, "View elevation in degrees")
        ->capture_default_str();
      command->add_flag("--edges", options.edges, "Draw the faces' edges");
      command
        ->add_option("--view-up", options.viewUp,
          "X,Y,Z: the direction that is up in the picture (default 0,1,0; 0,0,1 for a z-up mesh)")
        ->delimiter(',')
        ->expected(3)
        ->check(FiniteNumber());
      command
        ->add_option("--columns", options.columns, "Pictures per row of a strip (default: one row)")
        ->check(CLI::PositiveNumber);
      command
        ->add_option("--frame", options.frame,
          "Close-up: the camera frames this box, XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX in the meshes' "
          "units (default: the meshes' bounds)")
        ->delimiter(',')
        ->expected(6)
        ->check(FiniteNumber());
      command
        ->add_option("--color", options.color,
          "patch: a colour per base face; plain: one colour (for judging a shape); folds: "
          "plain with the faces folded over on --target's input in red (a .mimesh file, "
          "without --weights; reads that input)")
        ->check(CLI::IsMember({ "patch", "plain", "folds" }))
        ->capture_default_str();
      command->add_option("--normal-maps", options.normalMaps,
        "For a .mimesh file: the directory of its maps (`mimesh bake`), blended by --weights");
      AddLevelOption(command, options.level, options.leaves,
        "For a .mimesh file: the level to draw, or 'leaves' (the adaptive mesh of a local fit)");
      command
        ->add_option(
          "--target", options.target, "For a .mimesh file: the input whose shape is drawn")
        ->check(InputIndex())
        ->capture_default_str();
      command
        ->add_option("--weights", options.weights,
          "For a .mimesh file: blend weights w1,...,wK (>= 0, sum 1); several vectors separated "
          "by ';' make a strip of pictures")
        ->check(NonEmpty());
      command
        ->add_option(
          "--align", options.align, "With --weights: none, rigid or similarity (onto --target)")
        ->check(CLI::IsMember({ "none", "rigid", "similarity" }))
        ->capture_default_str();
      AddJsonFlag(command, options.json);
    },
    run);
}
Subcommand AddLandmarks(CLI::App& app)
{
#if MIMESH_CLI_RENDERING
  int (*run)(const LandmarksOptions&) = RunLandmarks;
#else
  int (*run)(const LandmarksOptions&) = nullptr;
#endif
  return Declare<LandmarksOptions>(
    app, "landmarks",
    "Suggest landmarks for K >= 2 meshes: the tips of each (limbs, tail, ears, horns: maxima of "
    "the average geodesic distance), matched across the meshes, written as a landmark file for "
    "`mimesh base --landmarks` (vtkMIMeshSuggestLandmarks)",
    [](CLI::App* command, LandmarksOptions& options)
    {
      command
        ->add_option(
          "meshes", options.meshes, "K >= 2 mesh files (at most 1000), in the order of the inputs")
        ->required()
        ->expected(2, CLI::detail::expected_max_vector_size);
      command->add_option("-o,--output", options.output, "Landmark file to write (.json)")
        ->required();
      command->add_option("--render", options.render,
        "Directory for pictures of each input with its tips numbered (landmarks green, by "
        "number; tips not matched orange, by vertex id): NAME_front.png and NAME_back.png");
      command
        ->add_option("--min-protrusion", options.minProtrusion,
          "A tip protrudes at least this times the square root of its mesh's area (the "
          "persistence of its maximum of the average geodesic distance)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
      command->add_option("--max-tips", options.maxTips, "At most this many tips per mesh (1-24)")
        ->check(CLI::Range(1, 24))
        ->capture_default_str();
      command
        ->add_option("--tolerance", options.tolerance,
          "Matched tips' geodesic distances may differ by this fraction of the larger")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
      AddJsonFlag(command, options.json);
    },
    run);
}
}
