#pragma once
// Strict reading of XML elements with tinyxml2: every error is a ConfigError naming
// file:line, the element and what was expected; unknown attributes and children are errors.

#include <initializer_list>
#include <memory>
#include <string>

#include "skate/config/config_error.h"
#include "skate/config/parameter_reader.h"
#include "skate/export.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace skate {

class SKATE_API XmlDocument {
 public:
  // Loads and parses; throws ConfigError with the parser's line on malformed XML.
  static XmlDocument Load(const std::string& path);
  static XmlDocument Parse(const std::string& text, const std::string& file_name);
  XmlDocument(XmlDocument&&) noexcept;
  ~XmlDocument();

  const tinyxml2::XMLElement& Root(const char* expected_name) const;
  const std::string& file() const { return file_; }

 private:
  XmlDocument(std::unique_ptr<tinyxml2::XMLDocument> doc, std::string file);
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
  std::string file_;
};

namespace xml {

SKATE_API std::string Describe(const tinyxml2::XMLElement& e);
[[noreturn]] SKATE_API void Fail(const std::string& file, const tinyxml2::XMLElement& e,
                                 const std::string& what);
// Throws for any attribute not in `allowed`.
SKATE_API void CheckAttributes(const std::string& file, const tinyxml2::XMLElement& e,
                               std::initializer_list<const char*> allowed);
// Throws for any child element not in `allowed`.
SKATE_API void CheckChildren(const std::string& file, const tinyxml2::XMLElement& e,
                             std::initializer_list<const char*> allowed);
SKATE_API std::string RequiredString(const std::string& file, const tinyxml2::XMLElement& e,
                                     const char* attribute);
SKATE_API std::string OptionalString(const tinyxml2::XMLElement& e, const char* attribute,
                                     const std::string& default_value);
SKATE_API double RequiredDouble(const std::string& file, const tinyxml2::XMLElement& e,
                                const char* attribute, double min, double max);
SKATE_API double OptionalDouble(const std::string& file, const tinyxml2::XMLElement& e,
                                const char* attribute, double default_value, double min,
                                double max);
// Exactly one child called `name` (or null if optional and absent).
SKATE_API const tinyxml2::XMLElement* Child(const std::string& file, const tinyxml2::XMLElement& e,
                                            const char* name, bool required);
// `<param name= value=>` children of `e` (no other children allowed).
SKATE_API ParameterReader ReadParams(const std::string& file, const tinyxml2::XMLElement& e,
                                     const std::string& owner);

}  // namespace xml
}  // namespace skate
