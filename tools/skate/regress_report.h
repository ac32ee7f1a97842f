#pragma once
// The report of `skate regress`: Table I (mean ± std over the trials of each gait) in Markdown
// and CSV beside the paper's numbers, the COT bands and ratios, and gnuplot figures.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "commands.h"

namespace skate::tools {

struct RegressGait {
  std::string gait, scenario, source;
  // Power mean, std; velocity mean, std; COT mean, std. NaN: not in the paper (ice).
  double paper[6] = {};
};

struct RegressBand {
  std::string check, meaning;
  double min{0.0}, max{0.0};
};

struct RegressReference {
  std::vector<RegressGait> gaits;  // configs/reference/paper_table1.csv
  std::vector<RegressBand> bands;  // configs/reference/cot_bands.csv
  const RegressGait* GaitOfScenario(const std::string& scenario) const;
};

RegressReference LoadRegressReference(const std::string& dir);

struct RegressRun {
  std::string scenario, gait, report, note, failed;
  int trial{1};
  long long seed{1};
  double friction_scale{1.0};
  double initial_yaw_deg{0.0};
  double link_mass_scale{1.0};
  double payload_mass{0.0};                          // kg, 0: none
  std::array<double, 3> payload_p_B{0.0, 0.0, 0.0};  // m
  int exit_code{0};
  double wall{0.0};
  bool have_summary{false}, pass{false};
  std::map<std::string, double> values;  // from summary.json
};

// "friction x1.10, link masses x1.05, payload 2.5 kg at (0.05, -0.03, 0.08) m" ("" nominal).
std::string DescribeConditions(const RegressRun& run);

// Writes table1.md, table1.csv, runs.csv, checks.txt and plots/*.png into options.report.
// Returns the checks that failed.
std::vector<std::string> WriteRegressReport(const RegressOptions& options,
                                            const RegressReference& reference,
                                            const std::vector<RegressRun>& runs, double wall);

}  // namespace skate::tools
