#pragma once
// Keyboard teleop: arrows or WASD change the command by steps, space stops (zero velocity),
// 1-4 pick the mode (stand, skate forward, skate backward, walk), q quits. Reads stdin in raw
// mode (TerminalRawMode).

#include <cstdint>
#include <memory>

#include "command_source.h"
#include "terminal_raw_mode.h"

namespace skate::teleop {

enum class Key : std::uint8_t {
  kNone,
  kForward,
  kBackward,
  kLeft,
  kRight,
  kStop,
  kQuit,
  kStand,
  kSkateForward,
  kSkateBackward,
  kWalk
};

// Turns bytes into keys, arrows being the three-byte escape sequences ESC [ A..D.
class KeyDecoder {
 public:
  Key Feed(unsigned char byte);

 private:
  int escape_state_{0};  // 0 none, 1 after ESC, 2 after ESC [
};

struct KeyboardSteps {
  double speed_step{0.05};  // m/s per key press
  double yaw_step{0.05};    // rad/s per key press
  double max_speed{1.0};
  double max_yaw_rate{0.5};
};

// The command after `key`; false for kQuit.
bool ApplyKey(Key key, const KeyboardSteps& steps, OperatorCommand* command);

class KeyboardSource : public CommandSource {
 public:
  // Puts stdin in raw mode; throws when stdin is not a terminal.
  explicit KeyboardSource(const KeyboardSteps& steps);
  bool Poll(std::chrono::milliseconds timeout, OperatorCommand* command) override;

 private:
  KeyboardSteps steps_;
  TerminalRawMode raw_;
  KeyDecoder decoder_;
};

}  // namespace skate::teleop
