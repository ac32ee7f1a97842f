#include "skate/config/xml_document.h"

#include <tinyxml2.h>

#include <cstring>
#include <map>

#include "parse_number.h"

namespace skate {

XmlDocument::XmlDocument(std::unique_ptr<tinyxml2::XMLDocument> doc, std::string file)
    : doc_(std::move(doc)), file_(std::move(file)) {}
XmlDocument::XmlDocument(XmlDocument&&) noexcept = default;
XmlDocument::~XmlDocument() = default;

namespace {
[[noreturn]] void ThrowParseError(const tinyxml2::XMLDocument& doc, tinyxml2::XMLError status,
                                  const std::string& file) {
  if (status == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
      status == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      status == tinyxml2::XML_ERROR_FILE_READ_ERROR) {
    throw ConfigError(file, 0, "", "cannot read the file (does it exist?)");
  }
  const char* what = doc.ErrorStr();
  throw ConfigError(file, doc.ErrorLineNum(), "",
                    std::string("malformed XML: ") + (what != nullptr ? what : "parse error"));
}
}  // namespace

XmlDocument XmlDocument::Load(const std::string& path) {
  auto doc = std::make_unique<tinyxml2::XMLDocument>();
  const tinyxml2::XMLError status = doc->LoadFile(path.c_str());
  if (status != tinyxml2::XML_SUCCESS) ThrowParseError(*doc, status, path);
  return XmlDocument(std::move(doc), path);
}

XmlDocument XmlDocument::Parse(const std::string& text, const std::string& file_name) {
  auto doc = std::make_unique<tinyxml2::XMLDocument>();
  const tinyxml2::XMLError status = doc->Parse(text.c_str(), text.size());
  if (status != tinyxml2::XML_SUCCESS) ThrowParseError(*doc, status, file_name);
  return XmlDocument(std::move(doc), file_name);
}

const tinyxml2::XMLElement& XmlDocument::Root(const char* expected_name) const {
  const tinyxml2::XMLElement* root = doc_->RootElement();
  if (root == nullptr) throw ConfigError(file_, 0, "", "no root element");
  if (expected_name != nullptr && std::strcmp(root->Name(), expected_name) != 0) {
    throw ConfigError(file_, root->GetLineNum(), xml::Describe(*root),
                      std::string("expected the root element <") + expected_name + ">");
  }
  return *root;
}

namespace xml {

std::string Describe(const tinyxml2::XMLElement& e) {
  std::string s = std::string("<") + e.Name();
  for (const char* key : {"name", "model", "class"}) {
    if (const char* v = e.Attribute(key)) {
      s += std::string(" ") + key + "=\"" + v + "\"";
      break;
    }
  }
  return s + ">";
}

void Fail(const std::string& file, const tinyxml2::XMLElement& e, const std::string& what) {
  throw ConfigError(file, e.GetLineNum(), Describe(e), what);
}

namespace {
std::string JoinAllowed(std::initializer_list<const char*> allowed) {
  std::string s;
  for (const char* a : allowed) s += (s.empty() ? "" : ", ") + std::string(a);
  return s.empty() ? "none" : s;
}
}  // namespace

void CheckAttributes(const std::string& file, const tinyxml2::XMLElement& e,
                     std::initializer_list<const char*> allowed) {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    bool ok = false;
    for (const char* name : allowed) ok = ok || std::strcmp(a->Name(), name) == 0;
    if (!ok) {
      Fail(file, e,
           std::string("unknown attribute '") + a->Name() +
               "'; expected one of: " + JoinAllowed(allowed));
    }
  }
}

void CheckChildren(const std::string& file, const tinyxml2::XMLElement& e,
                   std::initializer_list<const char*> allowed) {
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c != nullptr;
       c = c->NextSiblingElement()) {
    bool ok = false;
    for (const char* name : allowed) ok = ok || std::strcmp(c->Name(), name) == 0;
    if (!ok) {
      throw ConfigError(file, c->GetLineNum(), Describe(*c),
                        std::string("unknown element inside <") + e.Name() +
                            ">; expected one of: " + JoinAllowed(allowed));
    }
  }
}

std::string RequiredString(const std::string& file, const tinyxml2::XMLElement& e,
                           const char* attribute) {
  const char* v = e.Attribute(attribute);
  if (v == nullptr || *v == '\0') {
    Fail(file, e, std::string("missing required attribute '") + attribute + "'");
  }
  return v;
}

std::string OptionalString(const tinyxml2::XMLElement& e, const char* attribute,
                           const std::string& default_value) {
  const char* v = e.Attribute(attribute);
  return v == nullptr ? default_value : std::string(v);
}

namespace {
double ParseChecked(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute,
                    const char* text, double min, double max) {
  const auto value = internal::ParseFiniteDouble(text);
  if (!value || *value < min || *value > max) {
    Fail(file, e,
         std::string("attribute '") + attribute + "': expected a number in [" +
             std::to_string(min) + ", " + std::to_string(max) + "], got '" + text + "'");
  }
  return *value;
}
}  // namespace

double RequiredDouble(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute,
                      double min, double max) {
  return ParseChecked(file, e, attribute, RequiredString(file, e, attribute).c_str(), min, max);
}

double OptionalDouble(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute,
                      double default_value, double min, double max) {
  const char* v = e.Attribute(attribute);
  return v == nullptr ? default_value : ParseChecked(file, e, attribute, v, min, max);
}

const tinyxml2::XMLElement* Child(const std::string& file, const tinyxml2::XMLElement& e,
                                  const char* name, bool required) {
  const tinyxml2::XMLElement* c = e.FirstChildElement(name);
  if (c == nullptr) {
    if (required) Fail(file, e, std::string("missing required child element <") + name + ">");
    return nullptr;
  }
  if (const tinyxml2::XMLElement* again = c->NextSiblingElement(name)) {
    throw ConfigError(
        file, again->GetLineNum(), Describe(*again),
        std::string("duplicate element; expected one <") + name + "> inside <" + e.Name() + ">");
  }
  return c;
}

ParameterReader ReadParams(const std::string& file, const tinyxml2::XMLElement& e,
                           const std::string& owner) {
  CheckChildren(file, e, {"param"});
  std::map<std::string, ParameterReader::Entry> entries;
  for (const tinyxml2::XMLElement* p = e.FirstChildElement("param"); p != nullptr;
       p = p->NextSiblingElement("param")) {
    CheckAttributes(file, *p, {"name", "value"});
    const std::string name = RequiredString(file, *p, "name");
    const char* value = p->Attribute("value");
    if (value == nullptr) Fail(file, *p, "missing required attribute 'value'");
    if (!entries.emplace(name, ParameterReader::Entry{value, p->GetLineNum()}).second) {
      Fail(file, *p, "duplicate parameter '" + name + "'");
    }
  }
  return ParameterReader(file, e.GetLineNum(), owner, std::move(entries));
}

}  // namespace xml
}  // namespace skate
