#include "terminal_raw_mode.h"

#include <signal.h>
#include <unistd.h>

#include <stdexcept>

namespace skate::teleop {

namespace {

// For the signal handler, which may only make async-signal-safe calls (tcsetattr is one).
int g_fd = -1;
termios g_saved{};

void RestoreAndReraise(int signal_number) {
  if (g_fd >= 0) tcsetattr(g_fd, TCSANOW, &g_saved);
  raise(signal_number);  // SA_RESETHAND: the default action now
}

constexpr int kFatalSignals[] = {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGHUP};

}  // namespace

TerminalRawMode::TerminalRawMode(int fd) : fd_(fd) {
  if (isatty(fd) == 0 || tcgetattr(fd, &g_saved) != 0) {
    throw std::runtime_error("--keyboard needs a terminal on stdin (it is not a tty)");
  }
  g_fd = fd;
  struct sigaction action {};
  action.sa_handler = RestoreAndReraise;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int s : kFatalSignals) sigaction(s, &action, nullptr);
  termios raw = g_saved;
  // Keys one by one without echo; ISIG stays so Ctrl-C still raises SIGINT (handled).
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_iflag &= ~static_cast<tcflag_t>(IXON | ICRNL);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSANOW, &raw);
}

TerminalRawMode::~TerminalRawMode() {
  tcsetattr(fd_, TCSANOW, &g_saved);
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  for (int s : kFatalSignals) sigaction(s, &action, nullptr);
  g_fd = -1;
}

}  // namespace skate::teleop
