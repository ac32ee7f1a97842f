#include "skate/transport/messages.h"

#include "skate/transport/topics.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

namespace skate::transport {

const char* identity::Name(unsigned id) {
  switch (id) {
    case kHost:
      return "host";
    case kSim:
      return "sim";
    case kHal:
      return "hal";
    case kTeleop:
      return "teleop";
    case kObserver:
      return "observer";
    case kOdometry:
      return "odometry";
    default:
      return "unknown";
  }
}

Twist ToTwist(const OperatorCommand& command) {
  Twist twist;
  twist.linear = {command.v_forward, command.v_lateral, 0.0};
  twist.angular = {0.0, 0.0, command.yaw_rate};
  return twist;
}

void ApplyTwist(const Twist& twist, OperatorCommand* command) {
  command->v_forward = twist.linear.x();
  command->v_lateral = twist.linear.y();
  command->yaw_rate = twist.angular.z();
}

void ApplyMode(const ModeRequest& request, OperatorCommand* command) {
  command->mode = request.mode;
}

bool ParseModeText(const ModeText& text, ModeRequest* out) {
  const std::string_view t(text.text.data(), strnlen(text.text.data(), text.text.size()));
  struct Name {
    std::string_view text;
    SkateMode mode;
  };
  static constexpr Name kNames[] = {{"stand", SkateMode::kStand},
                                    {"skate_forward", SkateMode::kSkateForward},
                                    {"skate_backward", SkateMode::kSkateBackward},
                                    {"walk", SkateMode::kWalk}};
  if (t == "auto") {
    out->automatic = true;
    return true;
  }
  for (const Name& n : kNames) {
    if (t == n.text) {
      out->automatic = false;
      out->mode = n.mode;
      return true;
    }
  }
  return false;
}

RosTime ToRosTime(double seconds) {
  RosTime t;
  if (!(seconds > 0.0)) return t;
  const double whole = std::floor(seconds);
  t.sec = static_cast<std::int32_t>(whole);
  t.nanosec =
      static_cast<std::uint32_t>(std::min(999999999.0, std::round((seconds - whole) * 1e9)));
  return t;
}

void SetText(const char* text, std::array<char, kMaxText>* buffer) {
  const size_t n = text == nullptr ? 0 : strnlen(text, kMaxText - 1);
  std::fill(std::copy(text, text + n, buffer->begin()), buffer->end(), '\0');
}

}  // namespace skate::transport
