#include "skate/evaluation/summaries.h"

#include "skate/evaluation/json_file.h"

namespace skate::evaluation {
namespace {

// One list of fields per struct, read and written by the same macro: a field cannot be
// written and forgotten on reading.
// clang-format off (one field a line)
#define SKATE_SIM_SUMMARY_FIELDS(X) \
  X(steps)                          \
  X(physics_steps)                  \
  X(sim_time)                       \
  X(wall_time)                      \
  X(real_time_factor)               \
  X(total_mass)                     \
  X(seed)                           \
  X(initial_yaw_deg)                \
  X(max_coordinate_velocity)        \
  X(velocity_clamp_never_bound)     \
  X(non_finite_commands)            \
  X(resends)                        \
  X(host_lost)                      \
  X(ground_truth_readers)           \
  X(friction_scale)                 \
  X(friction_in_use)                \
  X(link_mass_scale)                \
  X(payload_mass)                   \
  X(declared_payload_mass)          \
  X(ideal_sensors)                  \
  X(wheel_encoders)                 \
  X(odometry_rate_hz)               \
  X(late_commands)                  \
  X(max_command_age)

#define SKATE_HOST_SUMMARY_FIELDS(X)  \
  X(ticks)                            \
  X(model_mass)                       \
  X(compute_p50_us)                   \
  X(compute_p99_us)                   \
  X(compute_max_us)                   \
  X(period_p50_us)                    \
  X(period_p99_us)                    \
  X(period_max_us)                    \
  X(overruns)                         \
  X(late_periods)                     \
  X(log_dropped)                      \
  X(fault)                            \
  X(fault_source)                     \
  X(fault_step)                       \
  X(operator_rejected)                \
  X(operator_accepted)                \
  X(operator_deadman_stops)           \
  X(operator_mode_rejected)           \
  X(operator_mode_changes)            \
  X(operator_first_command_time)      \
  X(operator_first_command_wall_time) \
  X(end)                              \
  X(deactivated)                      \
  X(exit_code)
// clang-format on

template <class T>
T ReadFields(const std::string& path, void (*read)(const Json&, T*, const std::string&)) {
  T summary;
  read(ReadJsonFile(path), &summary, path);
  return summary;
}

}  // namespace

#define SKATE_WRITE_FIELD(name) j[#name] = s.name;
#define SKATE_READ_FIELD(name) Get(j, #name, &s->name, file);

void WriteSummary(const std::string& path, const SimSummary& s) {
  Json j;
  SKATE_SIM_SUMMARY_FIELDS(SKATE_WRITE_FIELD)
  WriteJsonFile(path, j);
}

void WriteSummary(const std::string& path, const HostSummary& s) {
  Json j;
  SKATE_HOST_SUMMARY_FIELDS(SKATE_WRITE_FIELD)
  WriteJsonFile(path, j);
}

SimSummary ReadSimSummary(const std::string& path) {
  return ReadFields<SimSummary>(path, [](const Json& j, SimSummary* s, const std::string& file) {
    SKATE_SIM_SUMMARY_FIELDS(SKATE_READ_FIELD)
  });
}

HostSummary ReadHostSummary(const std::string& path) {
  return ReadFields<HostSummary>(path, [](const Json& j, HostSummary* s, const std::string& file) {
    SKATE_HOST_SUMMARY_FIELDS(SKATE_READ_FIELD)
  });
}

namespace {
Json ToJson(const RunSummary& s) {
  Json j;
  j["scenario"] = s.scenario;
  j["pass"] = s.pass;
  for (const auto& [name, value] : s.metrics) j[name] = value;
  j["failed"] = s.failed;
  if (!s.not_applicable.empty()) j["not_applicable"] = s.not_applicable;
  j["report"] = s.report;
  return j;
}
}  // namespace

void WriteSummary(const std::string& path, const RunSummary& s) { WriteJsonFile(path, ToJson(s)); }

std::string ToJsonLine(const RunSummary& s) { return ToJson(s).dump(); }

RunSummary ReadRunSummary(const std::string& path) {
  const Json j = ReadJsonFile(path);
  RunSummary s;
  Get(j, "scenario", &s.scenario, path);
  Get(j, "pass", &s.pass, path);
  Get(j, "failed", &s.failed, path);
  Get(j, "report", &s.report, path);
  if (j.contains("not_applicable")) Get(j, "not_applicable", &s.not_applicable, path);
  for (const auto& [key, value] : j.items()) {
    if (value.is_number()) s.metrics[key] = value.get<double>();
  }
  return s;
}

}  // namespace skate::evaluation
