#pragma once
// The summaries a run leaves in its report folder, each a typed struct with one writer and
// one reader (JSON, json_file.h). Writing throws when the file cannot be written; reading
// throws naming the file and the key when the file is missing, not JSON or incomplete.
//
//   sim_summary.json   skate-sim (and skate-robot-emulator, which simulates the same robot)
//   host_summary.json  skate-host
//   summary.json       skate run: the figures, the criteria that failed, pass
// The HAL's summaries (hal_summary.json, emulator_summary.json) live with the HAL
// (skate/hal/hal_summary.h), on the same JSON functions.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace skate::evaluation {

struct SimSummary {
  static constexpr const char* kFile = "sim_summary.json";
  std::int64_t steps{0};  // control steps completed
  std::int64_t physics_steps{0};
  double sim_time{0.0};          // s
  double wall_time{0.0};         // s
  double real_time_factor{0.0};  // sim_time / wall_time
  double total_mass{0.0};        // kg, the simulated multibody (robot + skates)
  std::uint64_t seed{0};
  double initial_yaw_deg{0.0};
  double max_coordinate_velocity{0.0};  // largest |generalized velocity| seen
  bool velocity_clamp_never_bound{false};
  std::int64_t non_finite_commands{0};
  std::uint64_t resends{0};  // lockstep sensor re-publications (normally around step 0)
  bool host_lost{false};
  // Readers of the ground truth at the end (the host must not be one): skate-sim's matched
  // readers of skate/ground_truth; 0 for the emulator, which publishes none; in process 1 when
  // the controller took it (a debugging estimator). -1: not measured, which fails the criterion.
  int ground_truth_readers{-1};
  // What the run varied and what the physics used (randomised and model-mismatch trials).
  double friction_scale{1.0};
  std::string friction_in_use;  // the combined coefficient of every contact pair
  double link_mass_scale{1.0};
  double payload_mass{0.0};           // kg, unknown to the controller (--payload)
  double declared_payload_mass{0.0};  // kg, the robot config's <payload>: in its model
  bool ideal_sensors{false};
  bool wheel_encoders{false};
  double odometry_rate_hz{0.0};
  // Control steps run with a command that answered older sensors than the step's own, and the
  // largest age (steps): the real-time loop's delay beyond lockstep (0 there).
  std::int64_t late_commands{0};
  std::int64_t max_command_age{0};
};

struct HostSummary {
  static constexpr const char* kFile = "host_summary.json";
  std::int64_t ticks{0};
  double model_mass{0.0};  // kg, the controller's robot model (URDF, skates, declared payloads)
  double compute_p50_us{0.0}, compute_p99_us{0.0}, compute_max_us{0.0};  // the control tick
  double period_p50_us{0.0}, period_p99_us{0.0}, period_max_us{0.0};     // between ticks
  std::int64_t overruns{0};      // ticks whose compute exceeded the control period
  std::int64_t late_periods{0};  // real time: periods longer than 1.5 control periods
  std::uint64_t log_dropped{0};
  std::string fault;         // "" when healthy
  std::string fault_source;  // estimator, planner, controller, host
  std::int64_t fault_step{-1};
  std::uint64_t operator_rejected{0}, operator_accepted{0}, operator_deadman_stops{0};
  std::uint64_t operator_mode_rejected{0};   // mode requests not understood (rt/skate/mode text)
  std::uint64_t operator_mode_changes{0};    // mode changes in force (requested or "auto")
  double operator_first_command_time{-1.0};  // s robot time, -1: none
  double operator_first_command_wall_time{-1.0};  // s CLOCK_REALTIME, -1: none
  std::string end;                                // how the loop ended (runtime::ToString(LoopEnd))
  bool deactivated{false};                        // every plugin's Deactivate ran
  int exit_code{0};
};

struct RunSummary {
  static constexpr const char* kFile = "summary.json";
  std::string scenario;
  bool pass{false};
  std::map<std::string, double> metrics;  // the figures (names: configs/pass_criteria.csv)
  std::vector<std::string> failed;        // failed criteria, with value and bound
  // Criteria that do not apply to the robot's skate, with why (criteria.h: NotApplicable);
  // written only when there are any.
  std::vector<std::string> not_applicable;
  std::string report;  // the report folder
};

void WriteSummary(const std::string& path, const SimSummary& summary);
void WriteSummary(const std::string& path, const HostSummary& summary);
void WriteSummary(const std::string& path, const RunSummary& summary);
// The line `skate run` prints: the run summary as one line of JSON.
std::string ToJsonLine(const RunSummary& summary);

SimSummary ReadSimSummary(const std::string& path);
HostSummary ReadHostSummary(const std::string& path);
RunSummary ReadRunSummary(const std::string& path);

}  // namespace skate::evaluation
