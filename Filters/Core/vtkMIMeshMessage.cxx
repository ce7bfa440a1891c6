#include "vtkMIMeshMessage.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMIMeshMessage);

std::string vtkMIMeshMessage::Text(const char* vtkMessage)
{
  std::string t = vtkMessage ? vtkMessage : "";
  for (const char* location : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (t.rfind(location, 0) == 0)
    {
      const auto newline = t.find('\n');
      t = newline == std::string::npos ? std::string() : t.substr(newline + 1);
      break;
    }
  }
  // "vtkClass (0x55d0): message": the first blank of the text opens the object's address.
  const auto open = t.find(" (0x");
  const auto close = t.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close &&
    t.find_first_of(" \n") == open)
  {
    t = t.substr(close + 3);
  }
  while (!t.empty() && (t.back() == '\n' || t.back() == ' '))
  {
    t.pop_back();
  }
  return t;
}
