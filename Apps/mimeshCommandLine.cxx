// The helpers of mimeshCommandLine.h that several subcommands use.
#include "mimeshCommandLine.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkMIMeshArrayNames.h"
#include "vtkMIMeshExtractLevel.h"
#include "vtkMIMeshHierarchy.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace
{
// The length of the valid UTF-8 sequence at text[i], or 0 if none starts there.
size_t SequenceLength(const std::string& text, size_t i)
{
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  size_t n = 0;
  unsigned char low = 0x80, high = 0xBF; // the second byte's range
  if (b < 0x80)
  {
    return 1;
  }
  if (b >= 0xC2 && b <= 0xDF)
  {
    n = 2;
  }
  else if (b >= 0xE0 && b <= 0xEF)
  {
    n = 3;
    low = b == 0xE0 ? 0xA0 : 0x80;  // no overlong forms
    high = b == 0xED ? 0x9F : 0xBF; // no surrogates
  }
  else if (b >= 0xF0 && b <= 0xF4)
  {
    n = 4;
    low = b == 0xF0 ? 0x90 : 0x80;
    high = b == 0xF4 ? 0x8F : 0xBF; // nothing above U+10FFFF
  }
  if (n == 0 || i + n > text.size() || byte(i + 1) < low || byte(i + 1) > high)
  {
    return 0;
  }
  for (size_t k = 2; k < n; ++k)
  {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF)
    {
      return 0;
    }
  }
  return n;
}

std::string EscapeInvalidUtf8(const std::string& text)
{
  std::string out;
  for (size_t i = 0; i < text.size();)
  {
    const size_t n = SequenceLength(text, i);
    if (n == 0)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", static_cast<unsigned char>(text[i]));
      out += escaped;
      ++i;
      continue;
    }
    out.append(text, i, n);
    i += n;
  }
  return out;
}

nlohmann::json WithValidStrings(const nlohmann::json& value)
{
  if (value.is_string())
  {
    return EscapeInvalidUtf8(value.get_ref<const std::string&>());
  }
  if (value.is_array())
  {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : value)
    {
      out.push_back(WithValidStrings(item));
    }
    return out;
  }
  if (value.is_object())
  {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.items())
    {
      out[EscapeInvalidUtf8(key)] = WithValidStrings(item);
    }
    return out;
  }
  return value;
}
}

namespace mimesh_cli
{
bool MakeDirectory(const std::string& dir)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
  {
    std::cerr << "mimesh: error: " << dir << ": cannot create the directory (" << ec.message()
              << ")\n";
    return false;
  }
  return true;
}

ProgressBar::ProgressBar(const std::string& label, bool enabled)
  : Label(label)
  , Terminal(enabled && isatty(STDERR_FILENO))
{
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(this);
  callback->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void* data)
    {
      auto* bar = static_cast<ProgressBar*>(self);
      const double p = std::clamp(*static_cast<double*>(data), 0.0, 1.0);
      const int filled = static_cast<int>(std::lround(30.0 * p));
      auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
      const char* text = algorithm ? algorithm->GetProgressText() : nullptr;
      std::cerr << "\r" << bar->Label << " [" << std::string(filled, '#')
                << std::string(30 - filled, ' ') << "] " << std::setw(3)
                << static_cast<int>(std::lround(100.0 * p)) << "%"
                << (text && *text ? std::string(" ") + text : std::string()) << "\033[K"
                << std::flush;
      bar->Drawn = true;
    });
  this->Callback = callback;
}

ProgressBar::~ProgressBar()
{
  if (this->Drawn)
  {
    std::cerr << "\n";
  }
}

void ProgressBar::Watch(vtkObject* algorithm)
{
  if (this->Terminal && algorithm)
  {
    algorithm->AddObserver(
      vtkCommand::ProgressEvent, static_cast<vtkCommand*>(this->Callback.Get()));
  }
}

std::string JsonText(const nlohmann::json& value)
{
  return WithValidStrings(value).dump(2);
}

std::vector<vtkSmartPointer<vtkMIMeshReader>> ConnectReaders(
  vtkAlgorithm* consumer, const std::vector<std::string>& files, int port)
{
  std::vector<vtkSmartPointer<vtkMIMeshReader>> readers;
  for (const auto& file : files)
  {
    auto reader = vtkSmartPointer<vtkMIMeshReader>::New();
    reader->SetFileName(file.c_str());
    consumer->AddInputConnection(port, reader->GetOutputPort());
    readers.push_back(reader);
  }
  return readers;
}

std::vector<std::string> InputFiles(vtkMIMeshHierarchy* h)
{
  std::vector<std::string> files;
  auto* names = vtkStringArray::SafeDownCast(
    h->GetFieldData()->GetAbstractArray(vtkMIMeshArrayNames::InputFiles()));
  for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
  {
    files.push_back(names->GetValue(k));
  }
  return files;
}

bool ParseWeights(const std::string& text, std::vector<double>& weights, std::string& error)
{
  weights.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const double w = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(w))
    {
      error = "--weights '" + text + "': '" + item + "' is not a number";
      return false;
    }
    weights.push_back(w);
  }
  if (weights.empty())
  {
    error = "--weights is empty";
    return false;
  }
  return true;
}

bool ParseImageSize(const std::string& text, int& width, int& height)
{
  static const std::regex pattern("([0-9]{1,4})x([0-9]{1,4})");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
  {
    return false;
  }
  width = std::stoi(m[1]);
  height = std::stoi(m[2]);
  return width >= 1 && height >= 1 && width <= 8192 && height <= 8192;
}

int AlignmentFromName(const std::string& name)
{
  return name == "rigid"        ? vtkMIMeshExtractLevel::ALIGN_RIGID
         : name == "similarity" ? vtkMIMeshExtractLevel::ALIGN_SIMILARITY
                                : vtkMIMeshExtractLevel::ALIGN_NONE;
}

CLI::Validator NonEmpty()
{
  return CLI::Validator([](std::string& text)
    { return text.empty() ? std::string("the value is empty") : std::string(); },
    "NOT EMPTY");
}

CLI::Validator FiniteNumber()
{
  return CLI::Validator(
    [](std::string& text)
    {
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      return text.empty() || *end != '\0' || !std::isfinite(x)
               ? "'" + text + "' is not a finite number"
               : std::string();
    },
    "NUMBER");
}

CLI::Validator CountFromZero(const std::string& what)
{
  return CLI::Validator(
    [what](std::string& text)
    {
      const bool digits = !text.empty() && text.size() <= 9 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "'" + text + "' is not " + what;
    },
    "INT >= 0");
}

CLI::Validator InputIndex()
{
  return CountFromZero("an input's index (0 for the first input, 1, 2, ...)");
}

bool OutputIsAnInput(const std::string& output, const std::vector<std::string>& inputs)
{
  for (const std::string& input : inputs)
  {
    std::error_code error;
    if (std::filesystem::equivalent(output, input, error) && !error)
    {
      std::cerr << "mimesh: error: the output " << output << " is the input " << input
                << ": writing it would destroy the input; choose another output\n";
      return true;
    }
  }
  return false;
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CLI::Option* AddLevelOption(CLI::App* command, int& level, bool& leaves, const std::string& help)
{
  const CLI::Validator levelOrLeaves(
    [](std::string& text) -> std::string
    {
      if (text == "leaves")
      {
        return {};
      }
      const bool digits =
        !text.empty() && text.size() < 4 &&
        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
      return digits ? std::string()
                    : "'" + text + "' is neither a level (0, 1, 2, ...) nor 'leaves'";
    },
    "LEVEL|leaves");
  return command
    ->add_option_function<std::string>(
      "--level",
      [&level, &leaves](const std::string& text)
      {
        leaves = text == "leaves";
        level = leaves ? -1 : std::stoi(text);
      },
      help)
    ->check(levelOrLeaves);
}
}
