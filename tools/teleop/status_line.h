#pragma once
// One line for the operator: the command being sent and what the robot reports.

#include <string>

#include "skate/types.h"
#include "teleop_link.h"

namespace skate::teleop {

std::string StatusLine(const OperatorCommand& command, const RobotStatus& status, int matched);

}  // namespace skate::teleop
