#pragma once
// Linux joystick teleop: reads `struct js_event` records (linux/joystick.h) from /dev/input/jsN
// — or from any file or FIFO of such records, which is how the tests drive it. The command is
// a pure function of the current axes and buttons (JoystickState::Command).

#include <array>
#include <cstdint>
#include <string>

#include "command_source.h"
#include "joystick_mapping.h"

struct js_event;

namespace skate::teleop {

class JoystickState {
 public:
  explicit JoystickState(const JoystickMapping& mapping) : mapping_(mapping) {}
  // One event (JS_EVENT_INIT flags are accepted: they report the initial state).
  void Apply(const js_event& event);
  // The command for the current axes and buttons; the mode stays as last selected.
  void Command(OperatorCommand* command);

 private:
  double Axis(int index, double scale) const;
  bool Button(int index) const { return index >= 0 && buttons_[index]; }

  JoystickMapping mapping_;
  std::array<std::int16_t, 256> axes_{};
  std::array<bool, 256> buttons_{};
  std::array<bool, 256> pressed_{};  // edges since the last Command(), for the mode buttons
  std::array<bool, 256> consumed_{};
};

class JoystickSource : public CommandSource {
 public:
  // Opens `device`; throws std::runtime_error naming it when it cannot.
  JoystickSource(const std::string& device, const JoystickMapping& mapping);
  ~JoystickSource() override;
  bool Poll(std::chrono::milliseconds timeout, OperatorCommand* command) override;
  const char* error() const override { return error_.empty() ? nullptr : error_.c_str(); }

 private:
  std::string device_;
  int fd_{-1};
  JoystickState state_;
  std::string error_;
  std::size_t partial_{0};  // bytes of an incomplete event already read
  unsigned char buffer_[8]{};
};

}  // namespace skate::teleop
