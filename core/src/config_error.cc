#include "skate/config/config_error.h"

namespace skate {
namespace {
std::string Format(const std::string& file, int line, const std::string& element,
                   const std::string& what) {
  std::string msg = file;
  if (line > 0) msg += ":" + std::to_string(line);
  msg += ": ";
  if (!element.empty()) msg += element + ": ";
  return msg + what;
}
}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& element,
                         const std::string& what)
    : std::runtime_error(Format(file, line, element, what)), file_(file), line_(line) {}

}  // namespace skate
