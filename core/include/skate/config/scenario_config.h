#pragma once
// A scenario (format 1): which robot, which world, how long, the operator's commands over time,
// and the pass criteria of the run.
//
//   <skate_scenario name="wheels_straight" format="1">
//     <robot config="../robots/anymal_b_wheels.xml"/>      relative to this file
//     <world file="../worlds/flat.xml"/>
//     <run duration="20" seed="1"/>                         s
//     <commands>                                            applied from `t` on, by step number
//       <at t="0" mode="stand"/>
//       <at t="1" forward="0.35" lateral="0" yaw_rate="0" mode="skate_forward"/>
//     </commands>
//     <criteria>
//       <criterion name="min_distance" value="5"/>          names from configs/pass_criteria.csv
//       <criterion name="max_estimator_glide_velocity_rms" value="0.05"
//                  without_wheel_encoders="0.12"/>          the bound when the run has none
//     </criteria>
//   </skate_scenario>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "skate/export.h"
#include "skate/types.h"

namespace skate {

struct TimedCommand {
  double time{0.0};  // s
  OperatorCommand command;
  int line{0};
};

struct Criterion {
  std::string name;
  double value{0.0};
  int line{0};
  // The bound for a run whose robot has no wheel encoders (taken off, or never declared), when
  // it differs: what the estimator achieves without them. NaN: `value` holds for both.
  double value_without_wheel_encoders{std::numeric_limits<double>::quiet_NaN()};
};

struct ScenarioConfig {
  std::string file;
  std::string name;
  std::string robot_config;  // absolute
  std::string world_file;    // absolute
  double duration{10.0};
  std::uint64_t seed{1};
  std::vector<TimedCommand> commands;  // increasing time
  std::vector<Criterion> criteria;

  // The command in force at `step` of a loop at `control_hz` (the last one with
  // round(t · control_hz) <= step; stand before the first). Real-time safe.
  OperatorCommand CommandAt(std::int64_t step, double control_hz) const;
};

SKATE_API ScenarioConfig LoadScenario(const std::string& path);
SKATE_API const char* ToString(SkateMode mode);
// "stand", "skate_forward", "skate_backward", "walk"; false if unknown.
SKATE_API bool ParseSkateMode(const std::string& text, SkateMode* mode);

}  // namespace skate
