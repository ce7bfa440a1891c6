/**
 * The one rule for refusing, shared by MIMesh's filters, readers and image sources: a
 * refusal is one error message, raised on the filter (its ErrorEvent observers and the
 * output window see it) and kept for its GetLastError(), and an empty output.
 * RequestData returns what Refuse returns: 0, a failed execution.
 */
#ifndef vtkMIMeshRefusal_h
#define vtkMIMeshRefusal_h

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkSetGet.h"

#include <string>

namespace vtkMIMeshRefusal
{
inline int Refuse(
  vtkAlgorithm* filter, std::string& lastError, vtkDataObject* output, const std::string& message)
{
  lastError = message;
  vtkErrorWithObjectMacro(filter, << message);
  output->Initialize();
  return 0;
}
}

#endif
