#include "skate/config/config_error.h"

namespace skate {
namespace {
std::string Format(const std::string& file, int line, const std::string& element,
                   const std::string& what) {
  std::string msg = file;
  // Appended piece by piece: `":" + std::to_string(line)` (a literal plus a temporary string)
  // trips GCC 12's -Wrestrict false positive in C++20 at -O3, an error under -Werror.
  if (line > 0) {
    msg += ':';
    msg += std::to_string(line);
  }
  msg += ": ";
  if (!element.empty()) {
    msg += element;
    msg += ": ";
  }
  msg += what;
  return msg;
}
}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& element,
                         const std::string& what)
    : std::runtime_error(Format(file, line, element, what)), file_(file), line_(line) {}

}  // namespace skate
