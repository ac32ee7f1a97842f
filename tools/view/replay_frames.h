#pragma once
// The moving part of a replay, resampled from a run's logs to the page's frame rate: every
// body's pose (forward kinematics of the ground truth's torso pose and joint angles), every
// foot's, every leg's contact (point, force, kind), the commanded and estimated velocity, and
// the plots' series, as data.js carries them (base64 float32, web/src/frames.js and plots.js
// read them).

#include "skate/evaluation/json_file.h"
#include "skate/evaluation/log_table.h"
#include "skate/evaluation/run_logs.h"
#include "skate/robot_setup.h"

namespace skate::view {

struct FrameSources {
  const ConfiguredRobot* robot{nullptr};
  const evaluation::RunInfo* info{nullptr};
  const evaluation::RunLogs* logs{nullptr};
  const evaluation::LogTable* derived{nullptr};  // derived.csv
  double gravity{9.81};                          // m/s², for the cost of transport
  double rate_hz{50.0};                          // frames per second of robot time
};

// {rate_hz, time, body_poses, foot_poses, contacts, velocities (commanded and estimated, in
// I), plan_poses (the planned torso, placed about the true one by the plan's offset from the
// estimate), footholds (per leg: the planned contact point off the planned torso, and the
// planned phase), plots}. Throws std::runtime_error naming the
// log when it has no rows.
evaluation::Json ExportFrames(const FrameSources& sources);

}  // namespace skate::view
