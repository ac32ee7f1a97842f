#include "skate/evaluation/criteria.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace skate::evaluation {
namespace {

bool IsMin(const std::string& name) { return name.rfind("min_", 0) == 0; }
bool IsMax(const std::string& name) { return name.rfind("max_", 0) == 0; }

}  // namespace

std::vector<CriteriaTableRow> LoadCriteriaTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the criteria table '" + path + "'");
  std::vector<CriteriaTableRow> rows;
  std::string line;
  int number = 1;
  if (!std::getline(in, line) || line.rfind("criterion,applies_to,value,meaning", 0) != 0) {
    throw std::runtime_error(path + ":1: expected the header criterion,applies_to,value,meaning");
  }
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::stringstream ss(line);
    CriteriaTableRow r;
    std::string value;
    std::getline(ss, r.criterion, ',');
    std::getline(ss, r.applies_to, ',');
    std::getline(ss, value, ',');
    std::getline(ss, r.meaning);
    r.line = number;
    char* end = nullptr;
    r.value = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": value '" + value +
                               "' is not a number");
    }
    if (!IsMin(r.criterion) && !IsMax(r.criterion)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": criterion '" + r.criterion +
                               "' is neither min_<metric> nor max_<metric>");
    }
    rows.push_back(r);
  }
  return rows;
}

std::string ScenarioKind(const ScenarioConfig& scenario, const std::string& skate_class) {
  if (scenario.name.find("turn") != std::string::npos) return "turning";
  if (scenario.name.find("incline") != std::string::npos) return "incline";
  if (skate_class == "skate::PointFoot") return "walking";
  return "skating";
}

std::vector<CriterionFailure> CheckCriteria(const std::vector<Criterion>& criteria,
                                            const Metrics& metrics,
                                            const std::string& scenario_file) {
  std::vector<CriterionFailure> failures;
  for (const Criterion& c : criteria) {
    const bool is_min = IsMin(c.name), is_max = IsMax(c.name);
    if (!is_min && !is_max) {
      throw std::invalid_argument(scenario_file + ":" + std::to_string(c.line) + ": criterion '" +
                                  c.name + "': expected min_<metric> or max_<metric>");
    }
    const std::string metric = c.name.substr(4);
    const auto it = metrics.values.find(metric);
    if (it == metrics.values.end()) {
      failures.push_back(
          {c.name, c.name + " cannot be evaluated: the run has no figure '" + metric + "'"});
      continue;
    }
    double bound = c.value;
    const char* condition = "";
    if (!std::isnan(c.value_without_wheel_encoders)) {
      // The bound depends on the run's sensors: a run that does not say cannot be judged.
      const auto encoders = metrics.values.find("wheel_encoders");
      if (encoders == metrics.values.end()) {
        failures.push_back({c.name, c.name +
                                        " cannot be evaluated: the run does not say whether it had "
                                        "wheel encoders (figure 'wheel_encoders')"});
        continue;
      }
      if (encoders->second == 0.0) {
        bound = c.value_without_wheel_encoders;
        condition = ", without wheel encoders";
      }
    }
    const bool ok = is_min ? it->second >= bound : it->second <= bound;
    if (!ok) {
      char text[256];
      std::snprintf(text, sizeof text, "%s (%.4g %s %.4g%s)", c.name.c_str(), it->second,
                    is_min ? "<" : ">", bound, condition);
      failures.push_back({c.name, text});
    }
  }
  return failures;
}

}  // namespace skate::evaluation
