#include "status_line.h"

#include <cstdio>

#include "skate/config/scenario_config.h"

namespace skate::teleop {

std::string StatusLine(const OperatorCommand& c, const RobotStatus& s, int matched) {
  char buf[512];
  int n = std::snprintf(buf, sizeof(buf), "cmd fwd %+5.2f m/s lat %+5.2f yaw %+5.2f rad/s %-14s",
                        c.v_forward, c.v_lateral, c.yaw_rate, ToString(c.mode));
  if (matched == 0) {
    n += std::snprintf(buf + n, sizeof(buf) - n, " | no robot listening");
  } else if (!s.have_controller) {
    n += std::snprintf(buf + n, sizeof(buf) - n, " | robot: no status yet");
  } else {
    const auto& r = s.controller;
    n += std::snprintf(buf + n, sizeof(buf) - n,
                       " | robot t %6.1f s x %+6.2f y %+6.2f vx %+5.2f %s%s", r.time, r.p_IB_I.x(),
                       r.p_IB_I.y(), r.v_IB_I.x(), r.state == 2 ? "FAULT " : "ok", r.fault.data());
  }
  if (s.have_hal && n < static_cast<int>(sizeof(buf))) {
    std::snprintf(buf + n, sizeof(buf) - n, " | hal %s%s", s.hal.estop_latched ? "ESTOP " : "ok ",
                  s.hal.reason.data());
  }
  return buf;
}

}  // namespace skate::teleop
