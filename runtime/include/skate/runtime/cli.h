#pragma once
// The command-line pieces every Skate process shares (CLI11), so each main only adds its own.

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "skate/runtime/loop_driver.h"

namespace skate::runtime {

// Lockstep defaults: a slow peer is not a dead one. On a busy machine a process can be
// descheduled for seconds; the lease and the step timeout outlast that, and `skate run` watches
// its children to report a dead one at once. Real time keeps the profile's 100 ms lease.
inline constexpr double kLockstepPeerLease = 5.0;     // s
inline constexpr double kLockstepStepTimeout = 30.0;  // s

struct LoopCli {
  std::optional<int> domain;
  bool realtime{false};
  double match_timeout{20.0};                 // s
  double step_timeout{kLockstepStepTimeout};  // s, lockstep
  std::optional<double> peer_lease;           // s; default lockstep 5, real time the profile's
  std::string report;
  std::string security;  // DDS-Security directory (skate security init)
  bool insecure{false};  // a "lan" profile without DDS-Security is meant (host, HAL)
  bool quiet{false};
};

// --domain, --realtime, --match-timeout, --step-timeout, --report, --security, -q. `peer` names
// the other side in the help ("the host", "the simulator/HAL"); `identity` the security
// identity; `report_what` what --report holds.
void AddLoopOptions(CLI::App* app, LoopCli* options, const char* peer, const char* identity,
                    const char* report_what);
// The loop's schedule and timeouts from them.
LoopOptions ToLoopOptions(const LoopCli& cli, double control_hz, std::int64_t steps);
// The lockstep topics' liveliness lease to ask the participant for (unset: the profile's).
std::optional<std::chrono::nanoseconds> PeerLease(const LoopCli& cli);

// Runs `body` with SIGINT/SIGTERM turned into stop requests; an exception becomes
// "<name>: <what>" on stderr and exit 2 (bad input: configs, files, arguments).
int RunMain(const char* name, const std::function<int()>& body);

}  // namespace skate::runtime
