/**
 * @class   vtkMIMeshMessage
 * @brief   the plain text of a VTK error or warning, for messages shown to users
 *
 * VTK hands errors around as "ERROR: In file.cxx, line 12\nvtkClass (0x55d0): message\n\n"
 * (through the output window) or "vtkClass (0x55d0): message" (to ErrorEvent observers).
 * Text() keeps "message": the location line and the object prefix go when present, and
 * trailing white space. Text that has neither is returned as it is (trimmed).
 *
 * @sa vtkMIMeshRefusal
 */
#ifndef vtkMIMeshMessage_h
#define vtkMIMeshMessage_h

#include "MIMeshFiltersCoreModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class MIMESHFILTERSCORE_EXPORT vtkMIMeshMessage : public vtkObject
{
public:
  static vtkMIMeshMessage* New();
  vtkTypeMacro(vtkMIMeshMessage, vtkObject);

  /// The message without VTK's location line and object prefix.
  static std::string Text(const char* vtkMessage);

protected:
  vtkMIMeshMessage() = default;
  ~vtkMIMeshMessage() override = default;

private:
  vtkMIMeshMessage(const vtkMIMeshMessage&) = delete;
  void operator=(const vtkMIMeshMessage&) = delete;
};

#endif
