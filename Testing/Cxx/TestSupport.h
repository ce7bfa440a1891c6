// Shared helpers of the C++ test suites: paths to the data and small file utilities.
#ifndef TestSupport_h
#define TestSupport_h

#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkObject;
class vtkPolyData;

namespace mimesh_test
{
/// A mesh extracted from libcgal-demo at configure time: Mesh("cow") -> .../cow.off.
std::string Mesh(const std::string& name);
/// A file under Testing/Data.
std::string TestData(const std::string& relative);
/// A fresh, empty directory under the test output directory, named after the running test.
std::string ScratchDirectory();
/// Writes `text` to `path`, replacing it.
void WriteText(const std::string& path, const std::string& text);
/// True when `path` exists.
bool Exists(const std::string& path);
/// The names in directory `dir`, sorted: what a write left there.
std::vector<std::string> Listing(const std::string& dir);

/// The regular octahedron (vertices +-x, +-y, +-z), 8 outward triangles: the smallest base mesh
/// whose faces all have three neighbours.
vtkSmartPointer<vtkPolyData> OctahedronMesh();

/// V - E + F of each patch of a cut mesh (cells grouped by vtkMIMeshArrayNames::PatchId()):
/// 1 for a disk. Empty when the cut mesh has no patch ids.
std::map<long long, int> PatchEulerCharacteristics(vtkPolyData* cut);

/// Collects the error and warning messages an object raises, instead of printing them.
class MessageCollector
{
public:
  /// Listens to `object` (and its executive, if an algorithm) until destroyed.
  explicit MessageCollector(vtkObject* object);
  ~MessageCollector();
  std::vector<std::string> Errors;   ///< the object's own
  std::vector<std::string> Warnings; ///< the object's own
  std::vector<std::string> Pipeline; ///< its executive's ("returned failure for request")

private:
  struct Listener;
  std::vector<Listener*> Listeners;
};

/// Records the progress an object reports (its ProgressEvent amounts, in order) while it lives.
class ProgressRecorder
{
public:
  explicit ProgressRecorder(vtkObject* object);
  ~ProgressRecorder();
  ProgressRecorder(const ProgressRecorder&) = delete;
  ProgressRecorder& operator=(const ProgressRecorder&) = delete;
  std::vector<double> Values;

private:
  vtkSmartPointer<vtkObject> Object;
  vtkSmartPointer<vtkCallbackCommand> Command;
  unsigned long Tag = 0;
};

/// Expects `writer`'s Write() to refuse with `expected` (a MIMesh writer's rule: 0, one error
/// raised, the same message in GetLastError()) and to leave the files of `dir` as `files`.
template <typename Writer>
void ExpectWriteRefused(Writer* writer, const std::string& expected, const std::string& dir,
  const std::vector<std::string>& files)
{
  MessageCollector messages(writer);
  EXPECT_EQ(writer->Write(), 0) << expected;
  EXPECT_EQ(writer->GetLastError(), expected);
  ASSERT_EQ(messages.Errors.size(), 1u) << expected;
  EXPECT_EQ(messages.Errors[0], expected);
  EXPECT_EQ(Listing(dir), files) << expected;
}
}

#endif
