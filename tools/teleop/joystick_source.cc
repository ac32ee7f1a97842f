#include "joystick_source.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace skate::teleop {

static_assert(sizeof(js_event) == 8, "the js_event ABI is 8 bytes");

void JoystickState::Apply(const js_event& e) {
  const auto type = static_cast<std::uint8_t>(e.type & ~JS_EVENT_INIT);
  if (type == JS_EVENT_AXIS) {
    axes_[e.number] = e.value;
  } else if (type == JS_EVENT_BUTTON) {
    const bool down = e.value != 0;
    if (down && !buttons_[e.number] && (e.type & JS_EVENT_INIT) == 0) {
      pressed_[e.number] = true;
      consumed_[e.number] = false;
    }
    buttons_[e.number] = down;
  }
}

double JoystickState::Axis(int index, double scale) const {
  if (index < 0) return 0.0;
  const double x = std::clamp(axes_[index] / 32767.0, -1.0, 1.0);
  if (std::abs(x) <= mapping_.deadzone) return 0.0;
  // Rescale past the dead zone so the command starts at zero, not at the dead zone's edge.
  const double s = (std::abs(x) - mapping_.deadzone) / (1.0 - mapping_.deadzone);
  return std::copysign(s, x) * scale;
}

void JoystickState::Command(OperatorCommand* c) {
  const bool enabled = mapping_.button_enable < 0 || Button(mapping_.button_enable);
  c->v_forward = enabled ? Axis(mapping_.axis_forward, mapping_.scale_forward) : 0.0;
  c->v_lateral = enabled ? Axis(mapping_.axis_lateral, mapping_.scale_lateral) : 0.0;
  c->yaw_rate = enabled ? Axis(mapping_.axis_yaw, mapping_.scale_yaw) : 0.0;
  const struct {
    int button;
    SkateMode mode;
  } modes[] = {{mapping_.button_stand, SkateMode::kStand},
               {mapping_.button_skate_forward, SkateMode::kSkateForward},
               {mapping_.button_skate_backward, SkateMode::kSkateBackward},
               {mapping_.button_walk, SkateMode::kWalk}};
  for (const auto& m : modes) {
    if (m.button >= 0 && pressed_[m.button] && !consumed_[m.button]) {
      c->mode = m.mode;
      consumed_[m.button] = true;
    }
  }
}

JoystickSource::JoystickSource(const std::string& device, const JoystickMapping& mapping)
    : device_(device), state_(mapping) {
  fd_ = open(device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error("--joystick " + device + ": cannot open: " + std::strerror(errno));
  }
}

JoystickSource::~JoystickSource() {
  if (fd_ >= 0) close(fd_);
}

bool JoystickSource::Poll(std::chrono::milliseconds timeout, OperatorCommand* command) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready <= 0) {  // timeout or signal: the sticks did not move
    state_.Command(command);
    return true;
  }
  // Drain what is there; a FIFO or device may hand over part of an event.
  bool more = true;
  for (int reads = 0; reads < 64; ++reads) {
    const ssize_t n = read(fd_, buffer_ + partial_, sizeof(buffer_) - partial_);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) break;
    if (n < 0) {
      error_ = "--joystick " + device_ + ": " + std::strerror(errno) + " (disconnected?)";
      more = false;
      break;
    }
    if (n == 0) {  // the writer of a FIFO/file closed: the input is over
      more = false;
      break;
    }
    partial_ += static_cast<std::size_t>(n);
    if (partial_ == sizeof(buffer_)) {
      js_event e{};
      std::memcpy(&e, buffer_, sizeof(e));
      state_.Apply(e);
      partial_ = 0;
    }
  }
  state_.Command(command);
  if (!more) command->v_forward = command->v_lateral = command->yaw_rate = 0.0;
  return more;
}

}  // namespace skate::teleop
