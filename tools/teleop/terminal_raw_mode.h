#pragma once
// The terminal in raw mode (no line buffering, no echo) for the keyboard teleop, restored
// however the process leaves: the destructor (normal exit, exception), and a handler for the
// fatal signals (SIGSEGV, SIGABRT, SIGBUS, SIGFPE) that restores it and re-raises. SIGINT and
// SIGTERM are left to the teleop's own handler, which ends the loop so the destructor runs.

#include <termios.h>

namespace skate::teleop {

class TerminalRawMode {
 public:
  // Throws std::runtime_error when `fd` is not a terminal.
  explicit TerminalRawMode(int fd);
  ~TerminalRawMode();
  TerminalRawMode(const TerminalRawMode&) = delete;
  TerminalRawMode& operator=(const TerminalRawMode&) = delete;

 private:
  int fd_;
};

}  // namespace skate::teleop
