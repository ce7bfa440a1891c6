/**
 * @class   vtkMIMeshStorageTable
 * @brief   the bytes a morph needs stored, MIMesh and normal maps, against its inputs as OBJ
 *          (the paper's Table 2)
 *
 * Paper section 4.1, Table 2: "the sum of data size needed for 3D morphing (MIMesh and two
 * normal map images)" against "the sum of data size of input meshes" saved as Wavefront OBJ
 * (ASCII). Measure():
 *
 * 1. takes the size of the MIMesh file (SetMIMeshFileName: a .mimesh file, binary or text as it
 *    was written) and of each normal map file (AddMapFileName: the K maps of `mimesh bake`, in
 *    the format they were written);
 * 2. writes each input mesh given (AddInput) as an OBJ (vtkMIMeshPolyDataWriter: VTK's
 *    vtkOBJWriter, the mesh as read: its `v` lines, and `vn`/`vt` lines only if it carries
 *    normals or texture coordinates) into a fresh temporary directory, takes its size, and
 *    removes it;
 * 3. fills the table, one row a file, and the totals.
 *
 * Table columns: Part (vtkStringArray: "MIMesh", "normal map", "input as OBJ"), File
 * (vtkStringArray: the file measured; for an input the name given to AddInput) and Bytes
 * (vtkTypeInt64Array). GetStoredBytes() is the MIMesh's and the maps' sum, GetInputBytes() the
 * inputs' as OBJ, GetRatio() their quotient (the paper's Table 2 reads 485 + 187 + 139 kB
 * against 818 + 260 kB, 0.75; its text says "50% less"). The ratio depends on how fine the
 * inputs are against the MIMesh's deepest level: M^L holds every input's position of each of
 * its vertices, so inputs coarser than M^L store in fewer bytes than their MIMesh.
 *
 * A refusal (no MIMesh file, a file that cannot be read, an input that cannot be written as
 * OBJ, no input) is one error (also GetLastError()) and an empty table; nothing is left in the
 * temporary directory.
 *
 * @sa vtkMIMeshPolyDataWriter vtkMIMeshHierarchyWriter vtkMIMeshImageWriter
 */
#ifndef vtkMIMeshStorageTable_h
#define vtkMIMeshStorageTable_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkObject.h"
#include "vtkPolyData.h"     // for the inputs kept
#include "vtkSmartPointer.h" // for the table and the inputs
#include "vtkTable.h"        // for the table kept

#include <string> // for std::string
#include <vector> // for std::vector

class MIMESHIOCORE_EXPORT vtkMIMeshStorageTable : public vtkObject
{
public:
  /// No files, no inputs.
  static vtkMIMeshStorageTable* New();
  vtkTypeMacro(vtkMIMeshStorageTable, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The MIMesh file measured. Default none.
  void SetMIMeshFileName(const std::string& file) { this->MIMeshFileName = file; }
  std::string GetMIMeshFileName() const { return this->MIMeshFileName; }
  ///@}

  /// A normal map file measured, one per input (in input order). Default none.
  void AddMapFileName(const std::string& file) { this->MapFileNames.push_back(file); }

  /// An input mesh, written as OBJ to be measured; `name` is the File column's entry (for
  /// example the file it was read from).
  void AddInput(const std::string& name, vtkPolyData* mesh);

  /// Forgets the map files and the inputs.
  void RemoveAll();

  /// Measures (see the class doc); false on a refusal.
  bool Measure();

  ///@{
  /// Of the last Measure(): the rows, the totals in bytes and their ratio (stored / inputs).
  vtkTable* GetTable() { return this->Table; }
  long long GetStoredBytes() const { return this->StoredBytes; }
  long long GetInputBytes() const { return this->InputBytes; }
  double GetRatio() const;
  ///@}

  /// The message of the last refusal, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshStorageTable();
  ~vtkMIMeshStorageTable() override;

  std::string MIMeshFileName;
  std::vector<std::string> MapFileNames;
  std::vector<std::string> InputNames;
  std::vector<vtkSmartPointer<vtkPolyData>> Inputs;
  vtkSmartPointer<vtkTable> Table;
  long long StoredBytes = 0;
  long long InputBytes = 0;
  std::string LastError;

private:
  vtkMIMeshStorageTable(const vtkMIMeshStorageTable&) = delete;
  void operator=(const vtkMIMeshStorageTable&) = delete;
};

#endif
