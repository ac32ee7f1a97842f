// Figures the processes report about themselves, taken from their summaries.

#include "skate/evaluation/metrics.h"

namespace skate::evaluation {

void SummaryFigures(const RunLogs& logs, Metrics* m) {
  m->values["loop_compute_p50_us"] = logs.host.compute_p50_us;
  m->values["loop_compute_p99_us"] = logs.host.compute_p99_us;
  m->values["loop_period_p99_us"] = logs.host.period_p99_us;
  m->values["loop_overruns"] = static_cast<double>(logs.host.overruns);
  m->values["real_time_factor"] = logs.sim.real_time_factor;
  // 1 when the robot carried wheel encoders (criteria may have a bound for runs without).
  m->values["wheel_encoders"] = logs.sim.wheel_encoders ? 1.0 : 0.0;
  m->values["velocity_clamp_bound"] = logs.sim.velocity_clamp_never_bound ? 0.0 : 1.0;
  // Readers of the ground-truth topic at the end of the run (the host must not be one); absent
  // when the simulator has no such topic, so a criterion on it cannot pass unevaluated.
  if (logs.sim.ground_truth_readers >= 0) {
    m->values["ground_truth_readers"] = logs.sim.ground_truth_readers;
  }
}

Metrics ComputeRunMetrics(const RunLogs& logs, const RunInfo& info, const FallRules& rules) {
  Metrics m;
  FallMetrics(logs, info, rules, &m);
  TravelMetrics(logs, info, &m);
  CostOfTransport(logs, info, &m);
  HostCostOfTransport(logs, info, &m);
  HeadingMetrics(logs, info, &m);
  StopMetrics(logs, info, &m);
  SkateContactMetrics(logs, info, &m);
  PushMetrics(logs, info, &m);
  TrackingMetrics(logs, info, &m);
  WalkingMetrics(logs, info, &m);
  WorkByPhase(logs, info, &m);
  SummaryFigures(logs, &m);
  m.values["fell"] = m.fell ? 1.0 : 0.0;
  return m;
}

}  // namespace skate::evaluation
