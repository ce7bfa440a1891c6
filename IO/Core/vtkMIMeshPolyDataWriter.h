/**
 * @class   vtkMIMeshPolyDataWriter
 * @brief   writes a mesh (.vtp, .obj, .ply, .stl or .off by extension) whole or not at all
 *
 * The data goes to a temporary name beside FileName and is renamed into place only when
 * complete (vtkMIMeshAtomicFile). .vtp keeps every array; the other formats keep geometry
 * and faces (and what the format itself stores). Write() returns 1 on success, 0 on failure
 * with GetLastError() naming the file.
 */
#ifndef vtkMIMeshPolyDataWriter_h
#define vtkMIMeshPolyDataWriter_h

#include "MIMeshIOCoreModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshPolyDataWriter : public vtkPolyDataAlgorithm
{
public:
  static vtkMIMeshPolyDataWriter* New();
  vtkTypeMacro(vtkMIMeshPolyDataWriter, vtkPolyDataAlgorithm);

  ///@{
  /// The file to write; its extension picks the format.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Updates the input and writes it; 1 on success.
  int Write();
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPolyDataWriter();
  ~vtkMIMeshPolyDataWriter() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  char* FileName;
  std::string LastError;

private:
  vtkMIMeshPolyDataWriter(const vtkMIMeshPolyDataWriter&) = delete;
  void operator=(const vtkMIMeshPolyDataWriter&) = delete;
};

#endif
