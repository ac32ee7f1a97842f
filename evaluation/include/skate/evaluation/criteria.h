#pragma once
// Pass criteria: the checked-in table (configs/pass_criteria.csv: criterion, applies_to, value,
// meaning) that no scenario may be looser than, and the check of a scenario's criteria
// against a run's figures. A criterion is min_<metric> or max_<metric>; one whose metric the
// run does not have cannot be evaluated, and fails.

#include <string>
#include <vector>

#include "skate/config/scenario_config.h"
#include "skate/evaluation/metrics.h"
#include "skate/evaluation/run_logs.h"

namespace skate::evaluation {

struct CriteriaTableRow {
  std::string criterion;   // min_<metric> / max_<metric>
  std::string applies_to;  // all, skating, walking, turning, incline
  double value{0.0};
  std::string meaning;
  int line{0};
};

// Throws std::runtime_error naming file:line on a malformed row.
std::vector<CriteriaTableRow> LoadCriteriaTable(const std::string& path);

// Which rows of the table a scenario must carry: "stopping" (named *stop*: skating, then asked
// to stand; their criteria are the stop's), "turning" (named *turn*: they stand while they
// turn), "incline" (*incline*: they roll downhill faster than commanded), "walking" (point
// feet), else "skating".
std::string ScenarioKind(const ScenarioConfig& scenario, const std::string& skate_class);

struct CriterionFailure {
  std::string criterion;
  std::string text;  // "max_roll_pitch (0.31 > 0.25)" or "... cannot be evaluated: ..."
};

// Every metric name a run's Metrics can carry, sorted: what a criterion min_/max_<name> may
// name. tests/evaluation keeps it equal to the keys the metric functions write.
const std::vector<std::string>& MetricNames();

// Before a run: "file:line: criterion 'x': ..." for each criterion that is not min_/max_ of a
// name of MetricNames() (it could never be evaluated). Empty when every name is known.
std::vector<std::string> CheckCriterionNames(const std::vector<Criterion>& criteria,
                                             const std::string& scenario_file);

// The one rule for which criteria apply to a robot, from what its skate declares (RunInfo:
// a wheel, a claw, gliding in stance): a wheel's metrics need a wheel, the pushes' metrics a
// claw on a gliding skate, the glide's metrics a gliding skate; everything else applies to
// every robot. Empty when `criterion` applies, else why not ("the skate has no wheel").
std::string NotApplicable(const std::string& criterion, const RunInfo& info);

// Throws std::invalid_argument naming the scenario file and line for a criterion that is not
// min_/max_.
std::vector<CriterionFailure> CheckCriteria(const std::vector<Criterion>& criteria,
                                            const Metrics& metrics,
                                            const std::string& scenario_file);

}  // namespace skate::evaluation
