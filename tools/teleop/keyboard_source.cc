#include "keyboard_source.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>

namespace skate::teleop {

Key KeyDecoder::Feed(unsigned char byte) {
  if (escape_state_ == 1) {
    escape_state_ = byte == '[' ? 2 : 0;
    return Key::kNone;
  }
  if (escape_state_ == 2) {
    escape_state_ = 0;
    switch (byte) {
      case 'A':
        return Key::kForward;
      case 'B':
        return Key::kBackward;
      case 'C':
        return Key::kRight;
      case 'D':
        return Key::kLeft;
      default:
        return Key::kNone;
    }
  }
  switch (byte) {
    case 0x1b:
      escape_state_ = 1;
      return Key::kNone;
    case 'w':
    case 'W':
      return Key::kForward;
    case 's':
    case 'S':
      return Key::kBackward;
    case 'a':
    case 'A':
      return Key::kLeft;
    case 'd':
    case 'D':
      return Key::kRight;
    case ' ':
      return Key::kStop;
    case 'q':
    case 'Q':
    case 0x03:  // Ctrl-C, should ISIG be off
      return Key::kQuit;
    case '1':
      return Key::kStand;
    case '2':
      return Key::kSkateForward;
    case '3':
      return Key::kSkateBackward;
    case '4':
      return Key::kWalk;
    default:
      return Key::kNone;
  }
}

bool ApplyKey(Key key, const KeyboardSteps& s, OperatorCommand* c) {
  switch (key) {
    case Key::kForward:
      c->v_forward = std::min(c->v_forward + s.speed_step, s.max_speed);
      break;
    case Key::kBackward:
      c->v_forward = std::max(c->v_forward - s.speed_step, -s.max_speed);
      break;
    case Key::kLeft:  // positive yaw rate turns left (C z up)
      c->yaw_rate = std::min(c->yaw_rate + s.yaw_step, s.max_yaw_rate);
      break;
    case Key::kRight:
      c->yaw_rate = std::max(c->yaw_rate - s.yaw_step, -s.max_yaw_rate);
      break;
    case Key::kStop:
      c->v_forward = c->v_lateral = c->yaw_rate = 0.0;
      break;
    case Key::kQuit:
      c->v_forward = c->v_lateral = c->yaw_rate = 0.0;
      return false;
    case Key::kStand:
      c->mode = SkateMode::kStand;
      break;
    case Key::kSkateForward:
      c->mode = SkateMode::kSkateForward;
      break;
    case Key::kSkateBackward:
      c->mode = SkateMode::kSkateBackward;
      break;
    case Key::kWalk:
      c->mode = SkateMode::kWalk;
      break;
    case Key::kNone:
      break;
  }
  return true;
}

KeyboardSource::KeyboardSource(const KeyboardSteps& steps) : steps_(steps), raw_(STDIN_FILENO) {}

bool KeyboardSource::Poll(std::chrono::milliseconds timeout, OperatorCommand* command) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return true;  // timeout or signal
  unsigned char buffer[64];
  const ssize_t n = read(STDIN_FILENO, buffer, sizeof(buffer));
  if (n == 0) return ApplyKey(Key::kQuit, steps_, command);  // terminal closed
  for (ssize_t i = 0; i < n; ++i) {
    if (!ApplyKey(decoder_.Feed(buffer[i]), steps_, command)) return false;
  }
  return true;
}

}  // namespace skate::teleop
