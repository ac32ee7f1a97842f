#pragma once
// The figures of a run, each a small function of the run's logs (run_logs.h) with its own
// unit test (tests/evaluation/). Everything physical comes from the simulator's ground truth;
// tracking compares the plan with the estimate the controller acted on; estimator errors
// compare the estimate with the truth; the host's own COT uses only what the host knew.
// Names are the criteria's (configs/pass_criteria.csv: min_<name> / max_<name>).
//
// Windows: "steady-state" figures use the rows with time >= RunInfo::window_start.

#include <map>
#include <string>

#include "skate/evaluation/run_logs.h"

namespace skate::evaluation {

// When a run counts as fallen (named parameters, not constants in a loop).
struct FallRules {
  double max_height_deviation{0.08};    // m: base height above the terrain, against its start
  double max_roll_pitch{0.25};          // rad: |roll|, |pitch| against the terrain below
  double max_other_contact_force{5.0};  // N: anything but a skate part touching the ground
};

struct Metrics {
  std::map<std::string, double> values;
  bool fell{false};
  std::string fell_reason;
};

// height_deviation, roll_pitch, non_skate_contact_force; fell / fell_reason.
void FallMetrics(const RunLogs& logs, const RunInfo& info, const FallRules& rules, Metrics* m);
// distance (m, whole run) and mean_speed (m/s, the window): net progress along the commanded
// direction — each physics step's displacement projected on the direction commanded then (the
// command's velocity direction in the true heading frame; the torso's forward axis when it is
// zero), summed, so turns count and sideways sway does not; path_length and path_speed: the
// path's length, sway included; straight_distance (along the initial heading, signed by the
// direction of travel); average_speed (net displacement over the window / its duration, eq. 5's
// v_avg); lateral_drift (from the initial heading line at the end).
void TravelMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// Eq. 5 over the window from the truth: positive_work, mean_positive_power, cot (net
// displacement), cot_along_path.
void CostOfTransport(const RunLogs& logs, const RunInfo& info, Metrics* m);
// The same from the host's own data (sensor torques × joint rates at the control rate, the
// estimator's displacement): positive_work_estimated, mean_positive_power_estimated,
// cot_estimated; host_cot_error = |cot_estimated - cot| / cot (needs CostOfTransport first).
void HostCostOfTransport(const RunLogs& logs, const RunInfo& info, Metrics* m);
// final_heading_change (unwrapped), step_turn_heading_change (from the first standing tick with
// a yaw rate).
void HeadingMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// The first stand request after skating: stop_speed (m/s, the truth's horizontal speed then),
// stop_time (s until at rest: every 0.25 s window from then on with a net speed below
// 0.02 m/s, until the run ends or skating is asked again) and stop_distance (m, the torso's
// path meanwhile). Absent without such a request, and stop_time / stop_distance absent if the
// robot is not at rest by then.
void StopMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// Skating only: front_wheel_contact (gliding pair on the ground), claw_contact_outside_push,
// wheel_speed_error (wheels only).
void SkateContactMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// Skating only: pushes, claw_bite_fraction, push_alternation, com_shift_before_push.
void PushMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// lateral_tracking_rms, height_tracking_rms, yaw_tracking_rms (plan vs estimate in C),
// estimator_roll_pitch_rms, estimator_lateral_velocity_rms, estimator_vertical_velocity_rms.
// Also EstimatorDriftMetrics.
void TrackingMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// What the estimator loses over a run: estimator_glide_velocity_rms (the estimate's velocity
// along its own horizontal heading against the truth's along the true heading, rows after
// max(2 s, window start)), estimator_yaw_drift (|unwrapped yaw change of the estimate − the
// truth's| at the end, rad), estimator_distance (the estimate's horizontal displacement, whole
// run) and estimator_distance_error (|that − the truth's| / the truth's; only when the truth
// moved at least 0.5 m).
void EstimatorDriftMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// commanded_speed, speed_error; with contact points: com_support_margin,
// three_foot_support_rows (COM over the support triangle while a leg swings).
void WalkingMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m);
// Positive joint work over the window split by the phase of the joint's leg: work_glide
// (stance), work_push, work_swing, J.
void WorkByPhase(const RunLogs& logs, const RunInfo& info, Metrics* m);
// From the processes' summaries: loop_compute_p50_us, loop_compute_p99_us, loop_period_p99_us,
// loop_overruns, real_time_factor, wheel_encoders (0/1), velocity_clamp_bound,
// ground_truth_readers (only when the simulator has a ground-truth topic).
void SummaryFigures(const RunLogs& logs, Metrics* m);

// Every figure above, plus fell (0/1).
Metrics ComputeRunMetrics(const RunLogs& logs, const RunInfo& info, const FallRules& rules = {});

// derived.csv for the regression plots: the torso and COM in the initial heading frame, the
// plan and estimate beside them, every leg's phase, contact point and normal force, the heading
// desired and true. Throws when the file cannot be written.
void WriteDerivedLog(const RunLogs& logs, const RunInfo& info, const std::string& path);

}  // namespace skate::evaluation
