#include "vtkMIMeshArrayNames.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMIMeshArrayNames);
