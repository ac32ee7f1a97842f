#pragma once
// skate regress's index.html: every run's replay (written with skate view's library), failed
// runs marked with their failing criteria, Table I and the figures (tools/view/run_index.h).

#include <string>
#include <vector>

#include "commands.h"
#include "regress_report.h"

namespace skate::tools {

// Writes the replays and options.report/index.html; a run whose replay cannot be written says
// why in the index. Throws std::runtime_error when the index cannot be written.
void WriteRegressIndex(const RegressOptions& options, const std::vector<RegressRun>& runs,
                       const std::vector<std::string>& figures);

}  // namespace skate::tools
