#include "TestSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshMessage.h"
#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace mimesh_test
{
std::string Mesh(const std::string& name)
{
  return std::string(MIMESH_MESH_DIR) + "/" + name + ".off";
}

std::string TestData(const std::string& relative)
{
  return std::string(MIMESH_TEST_DATA) + "/" + relative;
}

std::string ScratchDirectory()
{
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
    fs::path(MIMESH_TEST_OUTPUT) / (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

bool Exists(const std::string& path)
{
  return fs::exists(path);
}

std::vector<std::string> Listing(const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

vtkSmartPointer<vtkPolyData> OctahedronMesh()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  const double v[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (const auto& p : v)
  {
    points->InsertNextPoint(p);
  }
  auto faces = vtkSmartPointer<vtkCellArray>::New();
  for (int k = 0; k < 8; ++k)
  {
    const vtkIdType x = k & 1 ? 1 : 0, y = k & 2 ? 3 : 2, z = k & 4 ? 5 : 4;
    const bool even = ((k & 1) + ((k >> 1) & 1) + ((k >> 2) & 1)) % 2 == 0;
    const vtkIdType face[3] = { x, even ? y : z, even ? z : y };
    faces->InsertNextCell(3, face);
  }
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  return mesh;
}

std::map<long long, int> PatchEulerCharacteristics(vtkPolyData* cut)
{
  auto* patch =
    vtkIdTypeArray::SafeDownCast(cut->GetCellData()->GetArray(vtkMIMeshArrayNames::PatchId()));
  if (!patch)
  {
    return {};
  }
  std::map<long long, std::set<vtkIdType>> points;
  std::map<long long, std::set<std::pair<vtkIdType, vtkIdType>>> edges;
  std::map<long long, int> faces;
  for (vtkIdType c = 0; c < cut->GetNumberOfCells(); ++c)
  {
    const long long p = patch->GetValue(c);
    vtkIdType npts;
    const vtkIdType* pts;
    cut->GetCellPoints(c, npts, pts);
    ++faces[p];
    for (vtkIdType i = 0; i < npts; ++i)
    {
      points[p].insert(pts[i]);
      edges[p].insert(std::minmax(pts[i], pts[(i + 1) % npts]));
    }
  }
  std::map<long long, int> chi;
  for (const auto& [p, f] : faces)
  {
    chi[p] = static_cast<int>(points[p].size()) - static_cast<int>(edges[p].size()) + f;
  }
  return chi;
}
}

namespace mimesh_test
{
struct MessageCollector::Listener
{
  vtkSmartPointer<vtkObject> Object;
  unsigned long ErrorTag = 0, WarningTag = 0;
  vtkSmartPointer<vtkCallbackCommand> Command;
};

namespace
{
void Collect(vtkObject* caller, unsigned long event, void* clientData, void* callData)
{
  auto* collector = static_cast<MessageCollector*>(clientData);
  const bool fromExecutive = vtkExecutive::SafeDownCast(caller) != nullptr;
  const std::string text = vtkMIMeshMessage::Text(static_cast<const char*>(callData));
  if (fromExecutive)
  {
    collector->Pipeline.push_back(text);
    return;
  }
  (event == vtkCommand::ErrorEvent ? collector->Errors : collector->Warnings).push_back(text);
}
}

MessageCollector::MessageCollector(vtkObject* object)
{
  std::vector<vtkObject*> objects{ object };
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    objects.push_back(algorithm->GetExecutive());
  }
  for (vtkObject* o : objects)
  {
    auto* l = new Listener;
    l->Object = o;
    l->Command = vtkSmartPointer<vtkCallbackCommand>::New();
    l->Command->SetCallback(Collect);
    l->Command->SetClientData(this);
    l->ErrorTag = o->AddObserver(vtkCommand::ErrorEvent, l->Command);
    l->WarningTag = o->AddObserver(vtkCommand::WarningEvent, l->Command);
    this->Listeners.push_back(l);
  }
}

MessageCollector::~MessageCollector()
{
  for (Listener* l : this->Listeners)
  {
    l->Object->RemoveObserver(l->ErrorTag);
    l->Object->RemoveObserver(l->WarningTag);
    delete l;
  }
}

ProgressRecorder::ProgressRecorder(vtkObject* object)
  : Object(object)
  , Command(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->Command->SetClientData(this);
  this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* amount)
    { static_cast<ProgressRecorder*>(self)->Values.push_back(*static_cast<double*>(amount)); });
  this->Tag = object->AddObserver(vtkCommand::ProgressEvent, this->Command);
}

ProgressRecorder::~ProgressRecorder()
{
  this->Object->RemoveObserver(this->Tag);
}
}
