// mimesh_make_synthetic: makes one synthetic ground-truth pair (Data/Synthetic.md).
//
//   mimesh_make_synthetic INPUT OUTPUT.off --deformation bend|twist|scale --amount A
//     [--edge-length-factor F] [--iterations N] [--sidecar OUTPUT.json]
//     [--base BASE.json [--base-vertices 36]]
//
// Reads S^1 (any format vtkMIMeshReader knows), runs vtkMIMeshSyntheticPair, and writes S^2
// as OFF (coordinates with 17 significant digits, so that they read back exactly) and a JSON
// sidecar with everything needed to apply D again: the parameters, the reference box, the
// axes and the CGAL version. Both files are written under temporary names and renamed into
// place. With --base it also writes a base interpolation mesh for (S^1, S^2): the base
// vertices proposed on S^1 (vtkMIMeshProposeBaseMesh), each matched on S^2 through the known
// truth: the S^2 vertex whose true preimage is nearest. The build runs it for the cases in
// Data/SyntheticMeshes.cmake.
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshAtomicFile.h"
#include "vtkMIMeshBaseMeshWriter.h"
#include "vtkMIMeshMessage.h"
#include "vtkMIMeshPolyDataWriter.h"
#include "vtkMIMeshProposeBaseMesh.h"
#include "vtkMIMeshUntangleBaseMesh.h"
#include "vtkMIMeshReader.h"
#include "vtkMIMeshSyntheticPair.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
bool Write(const std::string& path, const std::string& text)
{
  std::string error;
  if (!vtkMIMeshAtomicFile::WriteText(path, text, &error))
  {
    std::cerr << "mimesh_make_synthetic: " << error << "\n";
    return false;
  }
  return true;
}

// Prints the error of an algorithm as one line ("...SyntheticPair (0x..): torus.off: genus 1,
// ..." -> "mimesh_make_synthetic: torus.off: genus 1, ..."); the pipeline's echo of it
// ("returned failure for request") is dropped.
void PrintError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  if (!clientData)
  {
    return;
  }
  const std::string text = vtkMIMeshMessage::Text(static_cast<const char*>(callData));
  std::cerr << "mimesh_make_synthetic: " << text << "\n";
}

void ReportErrors(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> print, drop;
  print->SetCallback(PrintError);
  print->SetClientData(algorithm);
  drop->SetCallback(PrintError);
  algorithm->AddObserver(vtkCommand::ErrorEvent, print);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, drop);
}

const char* Formula(int deformation)
{
  switch (deformation)
  {
    case vtkMIMeshSyntheticPair::BEND:
      return "D(x) = R_s(theta(x)) x, theta(x) = amount * pi / 180 * (x_a - c_a) / L_a: rotation "
             "about the line through c parallel to the shortest axis s";
    case vtkMIMeshSyntheticPair::TWIST:
      return "D(x) = R_a(theta(x)) x, theta(x) = amount * pi / 180 * (x_a - c_a) / L_a: rotation "
             "about the line through c parallel to the longest axis a";
    default:
      return "D(x)_a = c_a + (1 + amount / 100) (x_a - c_a), D(x)_k = c_k + (1 - amount / 200) "
             "(x_k - c_k) for k != a";
  }
}
} // namespace

int main(int argc, char* argv[])
{
  CLI::App app{ "Makes a synthetic ground-truth pair: S^2 = a remeshed, smoothly deformed copy "
                "of S^1 (see Data/Synthetic.md)." };
  std::string input, output, sidecar, deformationName;
  double amount = 0.0, edgeLengthFactor = 1.3;
  int iterations = 3;
  app.add_option("input", input, "S^1: a closed genus-0 triangle mesh")->required();
  app.add_option("output", output, "S^2, written as OFF")->required();
  app.add_option("--deformation", deformationName, "the deformation D")
    ->required()
    ->check(CLI::IsMember({ "bend", "twist", "scale" }));
  app.add_option("--amount", amount, "degrees (bend, twist) or percent (scale)")->required();
  app
    .add_option("--edge-length-factor", edgeLengthFactor,
      "target edge length of the remeshing / S^1's mean edge length")
    ->capture_default_str();
  app.add_option("--iterations", iterations, "iterations of the remeshing")->capture_default_str();
  app.add_option("--sidecar", sidecar, "the JSON sidecar (default: OUTPUT with .json)");
  std::string base;
  int baseVertices = 36;
  app.add_option("--base", base,
    "also write a base mesh for (INPUT, OUTPUT): vertices proposed on INPUT, matched on OUTPUT "
    "through the true preimages");
  app.add_option("--base-vertices", baseVertices, "base vertices wanted")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (sidecar.empty())
  {
    sidecar = std::filesystem::path(output).replace_extension(".json").string();
  }

  vtkNew<vtkMIMeshReader> reader;
  reader->SetFileName(input.c_str());
  vtkNew<vtkMIMeshSyntheticPair> pair;
  pair->SetInputConnection(reader->GetOutputPort());
  const int deformation = vtkMIMeshSyntheticPair::GetDeformationFromName(deformationName.c_str());
  pair->SetDeformation(deformation);
  pair->SetAmount(amount);
  pair->SetEdgeLengthFactor(edgeLengthFactor);
  pair->SetNumberOfIterations(iterations);
  ReportErrors(reader);
  ReportErrors(pair);
  // With a base mesh, its corners are chosen on S^1 first (the proposal's step 1 needs S^1
  // only; a second copy of S^1 stands in for S^2), and S^2 keeps them exactly: their
  // correspondence is then the truth itself, not the nearest remeshed vertex.
  std::vector<vtkIdType> kept;
  if (!base.empty())
  {
    vtkNew<vtkMIMeshProposeBaseMesh> corners;
    corners->SetTargetVertices(baseVertices);
    corners->AddInputConnection(reader->GetOutputPort());
    corners->AddInputConnection(reader->GetOutputPort());
    ReportErrors(corners);
    if (corners->GetExecutive()->Update() != 1)
    {
      return 1;
    }
    auto* ids = vtkIdTypeArray::SafeDownCast(
      corners->GetOutput()->GetPointData()->GetArray(vtkMIMeshArrayNames::CorrespondingVertex()));
    for (vtkIdType v = 0; ids && v < ids->GetNumberOfTuples(); ++v)
    {
      kept.push_back(ids->GetTypedComponent(v, 0));
    }
    pair->SetKeptVertices(kept);
  }
  if (pair->GetExecutive()->Update() != 1 || !pair->GetHasReferenceFrame())
  {
    return 1;
  }
  vtkPolyData* s2 = pair->GetOutput();

  double bounds[6];
  pair->GetReferenceBounds(bounds);
  int axes[3];
  vtkMIMeshSyntheticPair::SortAxesByExtent(bounds, axes);
  const nlohmann::ordered_json record = {
    { "format", "mimesh-synthetic" },
    { "version", 1 },
    { "source", std::filesystem::path(input).filename().string() },
    { "mesh", std::filesystem::path(output).filename().string() },
    { "tool", "mimesh_make_synthetic (Filters/Synthetic/Tools), vtkMIMeshSyntheticPair" },
    { "cgal_version", vtkMIMeshSyntheticPair::GetCGALVersion() },
    { "deformation", deformationName },
    { "amount", pair->GetExecutedAmount() },
    { "amount_unit", deformation == vtkMIMeshSyntheticPair::SCALE ? "percent" : "degrees" },
    { "formula", Formula(deformation) },
    { "reference_bounds", { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] } },
    { "axes", { { "longest", axes[0] }, { "middle", axes[1] }, { "shortest", axes[2] } } },
    { "edge_length_factor", pair->GetEdgeLengthFactor() },
    { "iterations", pair->GetNumberOfIterations() },
    { "kept_vertices", kept },
    { "input_mean_edge_length", pair->GetInputMeanEdgeLength() },
    { "target_edge_length", pair->GetTargetEdgeLength() },
    { "input_vertices", reader->GetOutput()->GetNumberOfPoints() },
    { "input_triangles", reader->GetOutput()->GetNumberOfPolys() },
    { "output_vertices", s2->GetNumberOfPoints() },
    { "output_triangles", s2->GetNumberOfPolys() },
  };
  vtkNew<vtkMIMeshPolyDataWriter> writer; // OFF by extension, 17 digits, whole or not at all
  writer->SetInputData(s2);
  writer->SetFileName(output.c_str());
  ReportErrors(writer);
  if (!writer->Write() || !Write(sidecar, record.dump(2) + "\n"))
  {
    return 1;
  }
  std::cout << output << ": " << s2->GetNumberOfPoints() << " vertices, " << s2->GetNumberOfPolys()
            << " triangles (" << input << ", " << deformationName << " " << amount << ")\n";
  if (base.empty())
  {
    return 0;
  }

  // S^2 as written: the base mesh names the OFF file as its second input.
  vtkNew<vtkPolyData> written;
  written->ShallowCopy(s2);
  vtkNew<vtkFieldData> fields;
  vtkNew<vtkStringArray> source;
  source->SetName(vtkMIMeshArrayNames::SourceFile());
  source->InsertNextValue(output);
  fields->AddArray(source);
  written->SetFieldData(fields);
  vtkNew<vtkMIMeshProposeBaseMesh> propose;
  propose->SetTargetVertices(baseVertices);
  propose->SetPreimageArrayName(vtkMIMeshArrayNames::TruePreimage());
  propose->AddInputConnection(reader->GetOutputPort());
  propose->AddInputData(written);
  ReportErrors(propose);
  // Then the connectivity is untangled, so that no curve detours on S^2 (as `mimesh base`).
  vtkNew<vtkMIMeshUntangleBaseMesh> untangle;
  untangle->SetBaseConnection(propose->GetOutputPort());
  untangle->AddMeshConnection(reader->GetOutputPort());
  untangle->AddInputData(1, written);
  ReportErrors(untangle);
  vtkNew<vtkMIMeshBaseMeshWriter> baseWriter;
  baseWriter->SetInputConnection(untangle->GetOutputPort());
  baseWriter->SetFileName(base.c_str());
  ReportErrors(baseWriter);
  if (!baseWriter->Write())
  {
    return 1;
  }
  std::cout << base << ": " << propose->GetOutput()->GetNumberOfPoints() << " base vertices, "
            << propose->GetOutput()->GetNumberOfPolys()
            << " triangles (matched through the true preimages); " << untangle->GetNumberOfDetoursBefore()
            << " curves detoured, " << untangle->GetFlips().size() << " base edges flipped, "
            << untangle->GetDetours().size() << " curves still detour\n";
  for (const auto& line : untangle->GetDetours())
  {
    std::cout << "  still: " << line << "\n";
  }
  return 0;
}
