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
//     </criteria>
//   </skate_scenario>

#include <cstdint>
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
