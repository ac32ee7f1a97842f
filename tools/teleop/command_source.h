#pragma once
// Where `skate teleop` gets the operator's command from: a scenario script, the keyboard or a
// joystick. The teleop loop asks the source for the command at its publishing rate.

#include <chrono>

#include "skate/types.h"

namespace skate::teleop {

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  // Waits at most `timeout` for input and updates `*command`. False when the input is over
  // (script finished, joystick closed, quit key); `*command` is then what to send last.
  virtual bool Poll(std::chrono::milliseconds timeout, OperatorCommand* command) = 0;
  // Set when the input failed (device error); the teleop exits non-zero with it.
  virtual const char* error() const { return nullptr; }
};

}  // namespace skate::teleop
