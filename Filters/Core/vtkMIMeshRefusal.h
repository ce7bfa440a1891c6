/**
 * The one rule for refusing, shared by MIMesh's filters, readers, writers and image sources:
 * a refusal is one error message, raised on the algorithm (its ErrorEvent observers and the
 * output window see it) and kept for its GetLastError(), and an empty output (a writer has
 * none: it leaves no file). RequestData returns what Refuse returns: 0, a failed execution.
 *
 * @sa vtkMIMeshFileWriter
 */
#ifndef vtkMIMeshRefusal_h
#define vtkMIMeshRefusal_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSetGet.h"

#include <string>

namespace vtkMIMeshRefusal
{
/// For an algorithm without an output (a writer): the message, raised and kept; returns 0.
inline int Refuse(vtkAlgorithm* algorithm, std::string& lastError, const std::string& message)
{
  lastError = message;
  vtkErrorWithObjectMacro(algorithm, << message);
  return 0;
}

/// The message, raised and kept, and `output` emptied; returns 0.
inline int Refuse(
  vtkAlgorithm* filter, std::string& lastError, vtkDataObject* output, const std::string& message)
{
  const int result = Refuse(filter, lastError, message);
  output->Initialize();
  return result;
}

/// Keeps an internal stage's errors and warnings, and its executive's echo of them, off the
/// output window: the algorithm that runs it makes the stage's message its own one message.
inline void Quiet(vtkAlgorithm* stage)
{
  vtkNew<vtkCallbackCommand> quiet;
  for (vtkObject* o :
    { static_cast<vtkObject*>(stage), static_cast<vtkObject*>(stage->GetExecutive()) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, quiet);
    o->AddObserver(vtkCommand::WarningEvent, quiet);
  }
}
}

#endif
