#pragma once
// Typed access to a plugin's own parameters, given in its XML element as
//   <param name="radius" value="0.04"/>
// Every getter that fails throws ConfigError naming file:line, the parameter and what was
// expected. A parameter in the file that the plugin never asks for is an error too
// (CheckAllUsed, called by the host after Configure): a misspelt name is never ignored.

#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <Eigen/Core>

#include "skate/config/config_error.h"
#include "skate/export.h"

namespace skate {

class SKATE_API ParameterReader {
 public:
  struct Entry {
    std::string value;
    int line{0};
  };

  // `owner` names the element, e.g. "<skate model=\"skate::WheelSkate\">".
  ParameterReader(std::string file, int line, std::string owner,
                  std::map<std::string, Entry> entries);
  ParameterReader() = default;  // no parameters
  // Parses `<param>` children of an XML snippet (for tests and tools).
  static ParameterReader FromXmlString(const std::string& xml, const std::string& file);

  double GetDouble(const std::string& name) const;
  double GetDouble(const std::string& name, double default_value) const;
  // Within [min, max] (inclusive); `unit` appears in the message, e.g. "m".
  double GetDouble(const std::string& name, double default_value, double min, double max,
                   const char* unit = "") const;
  int GetInt(const std::string& name, int default_value, int min, int max) const;
  bool GetBool(const std::string& name, bool default_value) const;
  std::string GetString(const std::string& name, const std::string& default_value) const;
  // One of `choices` (the default among them); anything else fails naming the choices.
  std::string GetChoice(const std::string& name, const std::string& default_value,
                        std::initializer_list<const char*> choices) const;
  // Exactly `size` whitespace-separated numbers.
  Eigen::VectorXd GetVector(const std::string& name, int size) const;
  Eigen::VectorXd GetVector(const std::string& name, const Eigen::VectorXd& default_value) const;

  bool Has(const std::string& name) const { return entries_.count(name) != 0; }
  // Throws ConfigError at the parameter's own line (the element's when it is absent): for a
  // plugin's checks beyond the typed accessors'.
  [[noreturn]] void Fail(const std::string& name, const std::string& what) const;
  // Throws ConfigError for the first parameter nobody asked for, listing the known ones.
  void CheckAllUsed() const;

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& owner() const { return owner_; }

 private:
  const Entry* Find(const std::string& name) const;
  double ParseDouble(const std::string& name, const Entry& entry) const;

  std::string file_;
  int line_{0};
  std::string owner_;
  std::map<std::string, Entry> entries_;
  mutable std::set<std::string> asked_;
};

}  // namespace skate
