#pragma once
// The report of `skate sweep`: sweep.csv (one row per job), sweep.json (what was swept, which
// shard), done.json (the done-marker), summary.md (per-parameter success rate and COT) and the
// robustness maps (PNG, gnuplot). The summary and the maps are always regenerated from the CSV,
// so one unsharded run and a merge of its shards write the same report.
//
// Map layout (docs/sweep.md; the test reads cells back): an 800 x 600 PNG, plot area from 15 %
// to 80 % of the width and from 15 % to 90 % of the height (from the bottom); the x parameter's
// values ascending left to right, the y parameter's bottom to top, one equal cell each; cell
// colour linear in RGB between red #d73027 (worse) and green #1a9850 (better), white where a
// cell has no value. Success rate: range [0, 1], 1 green. COT (mean over the cell's passing
// runs): range [min, max] of the cells (± 0.05 when they are equal), the lowest green.

#include <map>
#include <string>
#include <vector>

#include "sweep_spec.h"

namespace skate::tools {

struct SweepInfo {
  std::string name, spec_file, scenario;
  std::vector<SweepParameter> parameters;
  int seed_count{1};
  long long seed_base{1};
  std::string map_x, map_y;
  std::string log_level{"summary"};
  std::size_t jobs{0};
  int shard{0}, shards{1};
};
SweepInfo InfoOf(const SweepSpec& spec, int shard, int shards);
void WriteSweepInfo(const std::string& path, const SweepInfo& info);
SweepInfo ReadSweepInfo(const std::string& path);
// True when a and b describe the same sweep (shards aside).
bool SameSweep(const SweepInfo& a, const SweepInfo& b);

struct SweepRow {
  std::size_t job{0};
  std::vector<double> values;  // one per parameter
  long long seed{0};
  bool pass{false};
  int exit_code{0};
  std::string failed;  // failing criteria, "; "-separated
  double wall{0.0};    // s, the job's wall time
  std::map<std::string, double> metrics;
};

void WriteSweepCsv(const std::string& path, const SweepInfo& info,
                   const std::vector<SweepRow>& rows);
// Throws std::runtime_error "FILE:LINE: ..." on a malformed file.
std::vector<SweepRow> ReadSweepCsv(const std::string& path, const SweepInfo& info);

// summary.md and maps/ (success_rate.png, cot.png when the sweep has a map) from dir/sweep.csv.
// Throws when gnuplot fails.
void WriteSweepSummary(const std::string& dir, const SweepInfo& info);

}  // namespace skate::tools
