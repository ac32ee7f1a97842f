#pragma once
// skate sweep's index.html (tools/view/run_index.h): every job of sweep.csv with its parameters,
// pass or its failing criteria, and a link to its replay where its logs were kept (log level
// full: the replay is written into the job's folder), then summary.md and the maps.

#include <string>
#include <vector>

#include "sweep_report.h"

namespace skate::tools {

// Writes dir/index.html from dir/sweep.csv. A job's run folder is looked for in dir/runs and
// then in each of `shard_dirs`' runs (a merge). Throws std::runtime_error when the CSV cannot be
// read or the index written; a replay that cannot be written is said in the index.
void WriteSweepIndex(const std::string& dir, const SweepInfo& info,
                     const std::vector<std::string>& shard_dirs = {});

}  // namespace skate::tools
