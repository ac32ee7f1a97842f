#include "skate/evaluation/criteria.h"

#include <algorithm>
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
  if (scenario.name.find("stop") != std::string::npos) return "stopping";
  if (scenario.name.find("turn") != std::string::npos) return "turning";
  if (scenario.name.find("incline") != std::string::npos) return "incline";
  if (skate_class == "skate::PointFoot") return "walking";
  return "skating";
}

const std::vector<std::string>& MetricNames() {
  static const std::vector<std::string> names = {
      "average_speed",
      "claw_bite_fraction",
      "claw_contact_outside_push",
      "com_shift_before_push",
      "com_support_margin",
      "commanded_speed",
      "cot",
      "cot_along_path",
      "cot_estimated",
      "distance",
      "estimator_distance",
      "estimator_distance_error",
      "estimator_glide_velocity_rms",
      "estimator_lateral_velocity_rms",
      "estimator_roll_pitch_rms",
      "estimator_vertical_velocity_rms",
      "estimator_yaw_drift",
      "fell",
      "final_heading_change",
      "front_wheel_contact",
      "ground_truth_readers",
      "height_deviation",
      "height_tracking_rms",
      "host_cot_error",
      "lateral_drift",
      "lateral_tracking_rms",
      "loop_compute_p50_us",
      "loop_compute_p99_us",
      "loop_overruns",
      "loop_period_p99_us",
      "mean_positive_power",
      "mean_positive_power_estimated",
      "mean_speed",
      "non_skate_contact_force",
      "path_length",
      "path_speed",
      "positive_work",
      "positive_work_estimated",
      "push_alternation",
      "pushes",
      "real_time_factor",
      "roll_pitch",
      "speed_error",
      "step_turn_heading_change",
      "step_turn_path_length",
      "stop_distance",
      "stop_speed",
      "stop_time",
      "straight_distance",
      "three_foot_support_rows",
      "turn_radius",
      "velocity_clamp_bound",
      "wheel_encoders",
      "wheel_speed_error",
      "work_glide",
      "work_push",
      "work_swing",
      "yaw_tracking_rms",
  };
  return names;
}

std::string NotApplicable(const std::string& criterion, const RunInfo& info) {
  if (!IsMin(criterion) && !IsMax(criterion)) return "";  // CheckCriteria refuses it
  const std::string metric = criterion.substr(4);
  static const char* const kWheel[] = {"wheel_speed_error"};
  static const char* const kPush[] = {"claw_contact_outside_push", "claw_bite_fraction",
                                      "com_shift_before_push", "push_alternation", "pushes"};
  static const char* const kGlide[] = {"front_wheel_contact", "estimator_glide_velocity_rms"};
  auto in = [&metric](const auto& list) {
    return std::find(std::begin(list), std::end(list), metric) != std::end(list);
  };
  if (in(kWheel) && !(info.wheel_radius > 0.0)) return "the skate has no wheel";
  if (in(kPush) && !(info.skating && info.has_claws)) {
    return info.skating ? "the skate has no claw" : "the skate does not glide";
  }
  if (in(kGlide) && !info.skating) return "the skate does not glide";
  return "";
}

std::vector<std::string> CheckCriterionNames(const std::vector<Criterion>& criteria,
                                             const std::string& scenario_file) {
  std::vector<std::string> problems;
  const std::vector<std::string>& names = MetricNames();
  for (const Criterion& c : criteria) {
    const std::string where =
        scenario_file + ":" + std::to_string(c.line) + ": criterion '" + c.name + "': ";
    if (!IsMin(c.name) && !IsMax(c.name)) {
      problems.push_back(where + "expected min_<metric> or max_<metric>");
    } else if (!std::binary_search(names.begin(), names.end(), c.name.substr(4))) {
      problems.push_back(where + "no run has a figure '" + c.name.substr(4) +
                         "' (skate/evaluation/criteria.h: MetricNames)");
    }
  }
  return problems;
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
