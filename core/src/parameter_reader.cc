#include "skate/config/parameter_reader.h"

#include <sstream>
#include <vector>

#include "parse_number.h"
#include "skate/config/xml_document.h"

namespace skate {

ParameterReader::ParameterReader(std::string file, int line, std::string owner,
                                 std::map<std::string, Entry> entries)
    : file_(std::move(file)), line_(line), owner_(std::move(owner)), entries_(std::move(entries)) {}

ParameterReader ParameterReader::FromXmlString(const std::string& text, const std::string& file) {
  const XmlDocument doc = XmlDocument::Parse(text, file);
  const auto& root = doc.Root(nullptr);
  return xml::ReadParams(file, root, xml::Describe(root));
}

const ParameterReader::Entry* ParameterReader::Find(const std::string& name) const {
  asked_.insert(name);
  const auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second;
}

void ParameterReader::Fail(const std::string& name, const std::string& what) const {
  const auto it = entries_.find(name);
  const int line = it == entries_.end() ? line_ : it->second.line;
  throw ConfigError(file_, line, owner_ + " <param name=\"" + name + "\">", what);
}

double ParameterReader::ParseDouble(const std::string& name, const Entry& entry) const {
  const auto value = internal::ParseFiniteDouble(entry.value);
  if (!value) Fail(name, "expected a finite number, got '" + entry.value + "'");
  return *value;
}

double ParameterReader::GetDouble(const std::string& name) const {
  const Entry* e = Find(name);
  if (e == nullptr) {
    throw ConfigError(file_, line_, owner_,
                      "missing required parameter <param name=\"" + name + "\" value=\"...\"/>");
  }
  return ParseDouble(name, *e);
}

double ParameterReader::GetDouble(const std::string& name, double default_value) const {
  const Entry* e = Find(name);
  return e == nullptr ? default_value : ParseDouble(name, *e);
}

double ParameterReader::GetDouble(const std::string& name, double default_value, double min,
                                  double max, const char* unit) const {
  const double value = GetDouble(name, default_value);
  if (value < min || value > max) {
    std::ostringstream msg;
    msg << "expected a number in [" << min << ", " << max << "]" << (*unit ? " " : "") << unit
        << ", got " << value;
    Fail(name, msg.str());
  }
  return value;
}

int ParameterReader::GetInt(const std::string& name, int default_value, int min, int max) const {
  const Entry* e = Find(name);
  if (e == nullptr) return default_value;
  const auto value = internal::ParseInteger(e->value);
  if (!value || *value < min || *value > max) {
    Fail(name, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                   "], got '" + e->value + "'");
  }
  return static_cast<int>(*value);
}

bool ParameterReader::GetBool(const std::string& name, bool default_value) const {
  const Entry* e = Find(name);
  if (e == nullptr) return default_value;
  if (e->value == "true" || e->value == "1") return true;
  if (e->value == "false" || e->value == "0") return false;
  Fail(name, "expected true or false, got '" + e->value + "'");
}

std::string ParameterReader::GetString(const std::string& name,
                                       const std::string& default_value) const {
  const Entry* e = Find(name);
  return e == nullptr ? default_value : e->value;
}

std::string ParameterReader::GetChoice(const std::string& name, const std::string& default_value,
                                       std::initializer_list<const char*> choices) const {
  const std::string value = GetString(name, default_value);
  std::string listed;
  for (const char* c : choices) {
    if (value == c) return value;
    listed += (listed.empty() ? "" : ", ") + std::string(c);
  }
  Fail(name, "expected one of " + listed + ", got '" + value + "'");
}

Eigen::VectorXd ParameterReader::GetVector(const std::string& name, int size) const {
  const Entry* e = Find(name);
  if (e == nullptr) {
    throw ConfigError(file_, line_, owner_,
                      "missing required parameter <param name=\"" + name + "\" value=\"" +
                          std::to_string(size) + " numbers\"/>");
  }
  std::istringstream in(e->value);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    const auto v = internal::ParseFiniteDouble(token);
    if (!v) Fail(name, "expected " + std::to_string(size) + " numbers, got '" + e->value + "'");
    values.push_back(*v);
  }
  if (static_cast<int>(values.size()) != size) {
    Fail(name, "expected " + std::to_string(size) + " numbers, got " +
                   std::to_string(values.size()) + " ('" + e->value + "')");
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), size);
}

Eigen::VectorXd ParameterReader::GetVector(const std::string& name,
                                           const Eigen::VectorXd& default_value) const {
  if (!Has(name)) {
    asked_.insert(name);
    return default_value;
  }
  return GetVector(name, static_cast<int>(default_value.size()));
}

void ParameterReader::CheckAllUsed() const {
  for (const auto& [name, entry] : entries_) {
    if (asked_.count(name) != 0) continue;
    std::string known;
    for (const std::string& a : asked_) known += (known.empty() ? "" : ", ") + a;
    throw ConfigError(file_, entry.line, owner_ + " <param name=\"" + name + "\">",
                      "unknown parameter; this plugin reads: " +
                          (known.empty() ? std::string("no parameters") : known));
  }
}

}  // namespace skate
