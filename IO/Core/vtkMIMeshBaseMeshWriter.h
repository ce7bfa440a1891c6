/**
 * @class   vtkMIMeshBaseMeshWriter
 * @brief   writes a base interpolation mesh in the JSON format of vtkMIMeshBaseMeshReader
 *
 * The input is a vtkPolyData as vtkMIMeshBaseMeshReader makes it (triangles, point array
 * CorrespondingVertex, optional VertexName, field arrays InputFiles and EdgeMidPoints).
 * Input paths are written relative to the new file's directory. The file is laid out for
 * people: one vertex, triangle or mid-point entry per line. Reading the written file gives
 * back the same base mesh (a round trip loses nothing). The file appears only when it is
 * complete (vtkMIMeshAtomicFile); a malformed input fails with an error naming the array.
 *
 * With Landmarks on, it writes a landmark file instead (the format of vtkMIMeshLandmarkReader,
 * "mimesh-landmarks"): one landmark per point, its VertexName as the name (required), its
 * CorrespondingVertex ids and, where the point array LandmarkHow has one, its "how"; no
 * triangles. That is what vtkMIMeshSuggestLandmarks makes.
 *
 * @sa vtkMIMeshBaseMeshReader vtkMIMeshProposeBaseMesh vtkMIMeshUntangleBaseMesh
 */
#ifndef vtkMIMeshBaseMeshWriter_h
#define vtkMIMeshBaseMeshWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkWriter.h"

#include <string> // for std::string

class vtkPolyData;

class MIMESHIOCORE_EXPORT vtkMIMeshBaseMeshWriter : public vtkWriter
{
public:
  /// No file name.
  static vtkMIMeshBaseMeshWriter* New();
  vtkTypeMacro(vtkMIMeshBaseMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Write a landmark file instead of a base mesh (see the class doc). Default off.
  vtkSetMacro(Landmarks, bool);
  vtkGetMacro(Landmarks, bool);
  vtkBooleanMacro(Landmarks, bool);
  ///@}

  /// Writes the file; returns 1 on success, 0 on failure (see GetLastError).
  int Write() override;

  /// The message of the last failed write, or empty.
  std::string GetLastError() const { return this->LastError; }

  /// The file's text for `base`, with input paths relative to `directory`; empty and
  /// `error` set when `base` lacks what a base mesh needs.
  /// `landmarks`: the landmark file's text instead.
  static std::string Format(
    vtkPolyData* base, const std::string& directory, std::string* error, bool landmarks = false);

protected:
  vtkMIMeshBaseMeshWriter();
  ~vtkMIMeshBaseMeshWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName;
  bool Landmarks = false;
  std::string LastError;

private:
  vtkMIMeshBaseMeshWriter(const vtkMIMeshBaseMeshWriter&) = delete;
  void operator=(const vtkMIMeshBaseMeshWriter&) = delete;
};

#endif
