#pragma once
// The error every configuration problem raises: names file:line, the element, and what was
// expected, so a user can fix the file without reading code.

#include <stdexcept>
#include <string>

#include "skate/export.h"

namespace skate {

class SKATE_API ConfigError : public std::runtime_error {
 public:
  // Message: "<file>:<line>: <element>: <what>". line 0 means the file as a whole.
  ConfigError(const std::string& file, int line, const std::string& element,
              const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace skate
