/**
 * @class   vtkMIMeshPNGWriter
 * @brief   writes a PNG without ever leaving a half-written file
 *
 * vtkPNGWriter writes to a temporary name beside FileName, which is renamed into place
 * only when complete (vtkMIMeshAtomicFile). Write() returns 1 on success, 0 on failure
 * with GetLastError() naming the file.
 */
#ifndef vtkMIMeshPNGWriter_h
#define vtkMIMeshPNGWriter_h

#include "vtkImageAlgorithm.h"
#include "MIMeshIOCoreModule.h" // for export macro

#include <string> // for std::string

class MIMESHIOCORE_EXPORT vtkMIMeshPNGWriter : public vtkImageAlgorithm
{
public:
  static vtkMIMeshPNGWriter* New();
  vtkTypeMacro(vtkMIMeshPNGWriter, vtkImageAlgorithm);

  ///@{
  /// The file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// Updates the input and writes it; 1 on success.
  int Write();

  /// The message of the last failed write, or empty.
  std::string GetLastError() const { return this->LastError; }

protected:
  vtkMIMeshPNGWriter();
  ~vtkMIMeshPNGWriter() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;

  char* FileName;
  std::string LastError;

private:
  vtkMIMeshPNGWriter(const vtkMIMeshPNGWriter&) = delete;
  void operator=(const vtkMIMeshPNGWriter&) = delete;
};

#endif
