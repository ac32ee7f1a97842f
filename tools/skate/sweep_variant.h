#pragma once
// The sweep parameters that are not `skate run` options but edits of the job's scenario, robot
// config or world: the commanded speed and yaw rate (the scenario's commands), the terrain
// incline (the world's flat ground tilted), any plugin <param> by path (the robot config). A job
// that varies one of them runs a copy written into its own folder (scenario.xml, robot.xml,
// world.xml), every file path in the copies made absolute; the base files are never touched.
//
//   speed       m/s, the forward speed of every command that moves (skate_forward: +,
//   skate_backward:
//               −, walk: the sign as written)
//   yaw_rate    rad/s, of every command that moves and of every stand command that turns
//   incline     degrees, the world's <ground> tilted to rise along the robot's initial heading
//               (downhill when negative); a world without a flat <ground> is refused
//   PART/NAME   the <param name="NAME"> of the robot config's <PART> element (estimator, planner,
//               controller, skate), set or added, e.g. planner/swing_height
//   payload_declared  1: the job's payload (payload_mass at payload_x/y/z) is a <payload> of
//               the robot config, known to the controller's model, instead of skate run's
//               --payload; 0: the --payload (the robot config's copy is written all the same)

#include <string>

#include "sweep_spec.h"

namespace skate::tools {

// Whether `name` is one of the edits above (PART/NAME with a known part included).
bool IsVariantParameter(const std::string& name);

// The scenario job `job` runs: spec.scenario when none of its parameters is an edit, else the
// copy written into `job_dir`. Throws std::runtime_error naming the file and line of a base file
// that cannot take the edit.
std::string WriteJobScenario(const SweepSpec& spec, const SweepJob& job,
                             const std::string& job_dir);

// Writes job's copies into `dir` and configures its robot (plugins loaded, parameters read):
// throws std::runtime_error "SPEC:LINE: PART/NAME: what the plugin said" when a swept plugin
// parameter is refused, and the plain error for anything else.
void CheckJobConfigures(const SweepSpec& spec, const SweepJob& job, const std::string& dir);

}  // namespace skate::tools
