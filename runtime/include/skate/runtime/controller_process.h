#pragma once
// The controller side of a run, composed once for skate-host (over DDS) and the in-process
// runner: the control loop on a robot link, the logs, the status, the summary.

#include <string>

#include "skate/evaluation/summaries.h"
#include "skate/runtime/controller_node.h"
#include "skate/runtime/link.h"
#include "skate/runtime/loop_driver.h"

namespace skate::runtime {

struct ControllerSetup {
  ConfiguredRobot* robot{nullptr};  // configured (RobotParts::kAll)
  RobotLink* link{nullptr};
  OperatorSource* operator_source{nullptr};
  StatusSink* status{nullptr};            // optional
  StateTap* state_tap{nullptr};           // optional (ROS 2 state)
  const BaseGroundTruth* truth{nullptr};  // in-process only (see ControlLoop)
  std::string report;                     // logs + host_summary.json; "" writes none
  LoopOptions loop;
  double damping{2.0};  // N·m·s/rad, the safe state
  bool progress{false};
  const char* name{"skate-host"};
};

struct ControllerOutcome {
  LoopResult result;
  evaluation::HostSummary summary;
  int exit_code{0};
  // Wall-clock seconds of the loop and of closing its logs (not the set-up before it): what
  // skate-sim's real-time factor measures too.
  double loop_wall_s{0.0};
};

// Runs until the loop ends and writes host_summary.json (throws when it cannot be written, or
// when the logs could not be written completely). Prints one line of loop figures on stderr.
ControllerOutcome RunController(const ControllerSetup& setup);

}  // namespace skate::runtime
