#include "skate/runtime/cli.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

#include "skate/runtime/exit_codes.h"
#include "skate/runtime/stop_signal.h"

namespace skate::runtime {
namespace {
// The highest id whose UDP ports fit in 16 bits (7400 + 250 id); as transport's kMaxDomainId.
constexpr int kMaxDomain = 232;

std::chrono::nanoseconds Seconds(double s) {
  return std::chrono::nanoseconds(std::llround(s * 1e9));
}
}  // namespace

void AddLoopOptions(CLI::App* app, LoopCli* o, const char* peer, const char* identity,
                    const char* report_what) {
  app->add_option("--domain", o->domain, "DDS domain (overrides SKATE_DDS_DOMAIN and the config)")
      ->check(CLI::Range(0, kMaxDomain));
  app->add_flag("--realtime", o->realtime,
                "Run on the wall clock with the newest samples (default: lockstep)");
  app->add_option("--match-timeout", o->match_timeout,
                  std::string("Seconds to wait for ") + peer + " before step 0")
      ->check(CLI::Range(0.1, 3600.0));
  app->add_option("--step-timeout", o->step_timeout,
                  std::string("Lockstep: seconds to wait for ") + peer +
                      " in one step (default 30: a slow peer is not a dead one)")
      ->check(CLI::Range(0.01, 3600.0));
  app->add_option("--peer-lease", o->peer_lease,
                  std::string("Seconds after which a silent ") + peer +
                      " counts as dead (DDS liveliness of the lockstep topics; default 5 in "
                      "lockstep, 0.1 in real time)")
      ->check(CLI::Range(0.01, 3600.0));
  app->add_option("--report", o->report, std::string("Folder for ") + report_what);
  app->add_option("--security", o->security,
                  std::string("DDS-Security directory from `skate security init` (identity ") +
                      identity + "); default $SKATE_DDS_SECURITY, unset: off");
  app->add_flag("--insecure", o->insecure,
                "Allow a non-loopback DDS profile without DDS-Security (skate-host and skate-hal "
                "refuse it otherwise): anyone on the network may then command the robot");
  app->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
}

LoopOptions ToLoopOptions(const LoopCli& cli, double control_hz, std::int64_t steps) {
  LoopOptions o;
  o.schedule = cli.realtime ? Schedule::kRealTime : Schedule::kLockstep;
  o.period = 1.0 / control_hz;
  o.steps = steps;
  o.match_timeout = Seconds(cli.match_timeout);
  o.step_timeout = Seconds(cli.step_timeout);
  return o;
}

std::optional<std::chrono::nanoseconds> PeerLease(const LoopCli& cli) {
  if (cli.peer_lease) return Seconds(*cli.peer_lease);
  if (cli.realtime) return std::nullopt;  // the profile's 100 ms
  return Seconds(kLockstepPeerLease);
}

int RunMain(const char* name, const std::function<int()>& body) {
  InstallStopSignalHandlers();
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  }
}

}  // namespace skate::runtime
