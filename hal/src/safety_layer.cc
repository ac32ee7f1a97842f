#include "skate/hal/safety_layer.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace skate::hal {

const char* ToString(SafetyState state) {
  switch (state) {
    case SafetyState::kInactive:
      return "inactive";
    case SafetyState::kSoftStart:
      return "soft_start";
    case SafetyState::kRunning:
      return "running";
    case SafetyState::kTimeout:
      return "timeout";
    case SafetyState::kEStop:
      return "estop";
    case SafetyState::kFault:
      return "fault";
  }
  return "?";
}

namespace intervention {
const char* Name(int bit) {
  static constexpr const char* kNames[kCount] = {
      "non_finite",       "bad_command",  "torque_clamped", "position_clamped",
      "velocity_clamped", "gain_clamped", "position_limit", "overspeed",
      "timeout",          "estop",        "fault"};
  return bit >= 0 && bit < kCount ? kNames[bit] : "?";
}
}  // namespace intervention

JointLimits JointLimits::FromModel(const RobotModel& model) {
  const int n = model.num_joints();
  JointLimits l;
  l.q_min.resize(n);
  l.q_max.resize(n);
  l.qd_max.resize(n);
  l.tau_max.resize(n);
  for (int j = 0; j < n; ++j) {
    const RobotJoint& joint = model.joints()[j];
    l.names.push_back(joint.name);
    l.q_min[j] = joint.lower;
    l.q_max[j] = joint.upper;
    // A URDF without a limit gives 0: then nothing may move it (fail safe, not open).
    l.qd_max[j] = joint.velocity;
    l.tau_max[j] = joint.effort;
  }
  return l;
}

SafetyLayer::SafetyLayer(const JointLimits& limits, const SafetyOptions& options)
    : limits_(limits), options_(options) {
  const int n = num_joints();
  last_good_.SizeFor(n);
  last_good_.SetDamping(options_.damping_kd);
  out_.SizeFor(n);
  out_.SetDamping(options_.damping_kd);
}

void SafetyLayer::Activate() {
  state_ = SafetyState::kInactive;
  have_command_ = false;
  command_age_ = 0;
  ramp_period_ = 0;
  last_good_.SetDamping(options_.damping_kd);
}

void SafetyLayer::EngageEStop(const char* cause) {
  if (!estop_) {
    ++counters_.estops;
    estop_cause_ = cause != nullptr ? cause : "e-stop";
  }
  estop_ = true;
}

bool SafetyLayer::ResetEStop() {
  if (!estop_) return false;
  estop_ = false;
  ++counters_.resets;
  return true;
}

void SafetyLayer::SetFault(const char* reason) {
  fault_ = true;
  fault_reason_ = reason != nullptr ? reason : "fault";
}

void SafetyLayer::ClearFault() { fault_ = false; }

void SafetyLayer::Note(std::uint32_t bit, int priority, const char* format, ...) {
  interventions_ |= bit;
  if (priority <= reason_priority_) return;
  reason_priority_ = priority;
  va_list args;
  va_start(args, format);
  std::vsnprintf(reason_.data(), reason_.size(), format, args);
  va_end(args);
}

void SafetyLayer::Damp(int j) {
  out_.mode[j] = JointMode::kDamping;
  out_.tau_ff[j] = 0.0;
  out_.q_d[j] = 0.0;
  out_.qd_d[j] = 0.0;
  out_.kp[j] = 0.0;
  out_.kd[j] = options_.damping_kd;
}

bool SafetyLayer::Validate(const JointCommand& c) {
  const int n = num_joints();
  if (static_cast<int>(c.mode.size()) != n || c.tau_ff.size() != n || c.q_d.size() != n ||
      c.qd_d.size() != n || c.kp.size() != n || c.kd.size() != n) {
    Note(intervention::kBadCommand, 6, "command rejected: %d joints, expected %d",
         static_cast<int>(c.mode.size()), n);
    return false;
  }
  for (int j = 0; j < n; ++j) {
    if (static_cast<std::uint8_t>(c.mode[j]) > static_cast<std::uint8_t>(JointMode::kDamping)) {
      Note(intervention::kBadCommand, 6, "command rejected: unknown mode %d at %s",
           static_cast<int>(c.mode[j]), limits_.names[j].c_str());
      return false;
    }
    const double values[5] = {c.tau_ff[j], c.q_d[j], c.qd_d[j], c.kp[j], c.kd[j]};
    static constexpr const char* kFields[5] = {"tau_ff", "q_d", "qd_d", "kp", "kd"};
    for (int f = 0; f < 5; ++f) {
      if (!std::isfinite(values[f])) {
        Note(intervention::kNonFinite, 7, "command rejected: %s = %g at %s", kFields[f], values[f],
             limits_.names[j].c_str());
        return false;
      }
    }
  }
  return true;
}

const JointCommand& SafetyLayer::Update(const SensorFrame& sensors, const JointCommand* command) {
  const int n = num_joints();
  interventions_ = 0;
  reason_priority_ = -1;
  reason_[0] = '\0';

  bool fresh = false;
  if (command != nullptr) {
    if (Validate(*command)) {
      for (int j = 0; j < n; ++j) last_good_.mode[j] = command->mode[j];
      last_good_.tau_ff = command->tau_ff;
      last_good_.q_d = command->q_d;
      last_good_.qd_d = command->qd_d;
      last_good_.kp = command->kp;
      last_good_.kd = command->kd;
      last_good_.wheel_lock = command->wheel_lock;
      last_good_.step = command->step;
      have_command_ = true;
      command_age_ = 0;
      fresh = true;
      ++counters_.commands_accepted;
    } else {
      ++counters_.commands_rejected;
    }
  }
  if (!fresh && have_command_) ++command_age_;

  const SafetyState previous = state_;
  if (fault_) {
    state_ = SafetyState::kFault;
    Note(intervention::kFault, 9, "fault: %s", fault_reason_);
  } else if (estop_) {
    state_ = SafetyState::kEStop;
    Note(intervention::kEStop, 10, "%s latched: damping until reset", estop_cause_);
  } else if (!have_command_) {
    state_ = SafetyState::kInactive;
  } else if (command_age_ >= options_.command_timeout_periods) {
    state_ = SafetyState::kTimeout;
    if (previous != SafetyState::kTimeout) ++counters_.timeouts;
    Note(intervention::kTimeout, 8, "command timeout: newest command %lld periods old",
         static_cast<long long>(command_age_));
  } else if (previous != SafetyState::kSoftStart && previous != SafetyState::kRunning) {
    // Out of a safe state (first command, timeout over, e-stop reset, fault cleared).
    ramp_period_ = 0;
    state_ = options_.soft_start_periods > 0 ? SafetyState::kSoftStart : SafetyState::kRunning;
  }

  out_.step = sensors.step;
  // The wheel locks as last asked, in every state: damping, a timeout or an e-stop neither lets
  // a parked robot roll away nor brakes a gliding one (JointCommand::SetDamping).
  out_.wheel_lock = last_good_.wheel_lock;
  if (state_ != SafetyState::kSoftStart && state_ != SafetyState::kRunning) {
    for (int j = 0; j < n; ++j) Damp(j);
  } else {
    double alpha = 1.0;
    if (state_ == SafetyState::kSoftStart) {
      alpha = static_cast<double>(ramp_period_ + 1) / options_.soft_start_periods;
      if (++ramp_period_ >= options_.soft_start_periods) state_ = SafetyState::kRunning;
    }
    const bool measured = sensors.q.size() == n && sensors.qd.size() == n;
    for (int j = 0; j < n; ++j) {
      const char* name = limits_.names[j].c_str();
      const JointMode mode = last_good_.mode[j];
      out_.mode[j] = mode;
      const double tau_limit = limits_.tau_max[j] * options_.torque_scale;
      double tau = last_good_.tau_ff[j];
      if (std::abs(tau) > tau_limit) {
        Note(intervention::kTorqueClamped, 3, "tau_ff %.4g clamped to %.4g at %s", tau,
             std::copysign(tau_limit, tau), name);
        tau = std::clamp(tau, -tau_limit, tau_limit);
      }
      if (alpha < 1.0) tau = std::clamp(tau, -tau_limit * alpha, tau_limit * alpha);
      out_.tau_ff[j] = tau;
      const bool pv = mode == JointMode::kPositionVelocity;
      const double lo = limits_.q_min[j] + options_.position_margin;
      const double hi = limits_.q_max[j] - options_.position_margin;
      double q_d = last_good_.q_d[j];
      if (pv && (q_d < lo || q_d > hi)) {
        Note(intervention::kPositionClamped, 2, "q_d %.4g outside [%.4g, %.4g] at %s", q_d, lo, hi,
             name);
      }
      out_.q_d[j] = pv ? std::clamp(q_d, lo, hi) : q_d;
      double qd_d = last_good_.qd_d[j];
      if (pv && std::abs(qd_d) > limits_.qd_max[j]) {
        Note(intervention::kVelocityClamped, 2, "qd_d %.4g clamped to ±%.4g at %s", qd_d,
             limits_.qd_max[j], name);
        qd_d = std::clamp(qd_d, -limits_.qd_max[j], limits_.qd_max[j]);
      }
      out_.qd_d[j] = qd_d;
      double kp = last_good_.kp[j], kd = last_good_.kd[j];
      if (kp < 0.0 || kp > options_.kp_max || kd < 0.0 || kd > options_.kd_max) {
        Note(intervention::kGainClamped, 1,
             "gains kp %.4g kd %.4g outside [0, %.4g] x [0, %.4g] at %s", kp, kd, options_.kp_max,
             options_.kd_max, name);
        kp = std::clamp(kp, 0.0, options_.kp_max);
        kd = std::clamp(kd, 0.0, options_.kd_max);
      }
      if (alpha < 1.0) {
        kp *= alpha;
        kd = mode == JointMode::kDamping ? kd : kd * alpha;
      }
      out_.kp[j] = kp;
      out_.kd[j] = kd;
      if (!measured) continue;
      const double q = sensors.q[j], qd = sensors.qd[j];
      if ((mode == JointMode::kTorque || pv) &&
          ((q > limits_.q_max[j] && tau > 0.0) || (q < limits_.q_min[j] && tau < 0.0))) {
        Note(intervention::kPositionLimit, 4, "%s at %.4g past its limit, torque %.4g: damping",
             name, q, tau);
        Damp(j);
      }
      if (!std::isfinite(qd) || std::abs(qd) > options_.overspeed_factor * limits_.qd_max[j]) {
        Note(intervention::kOverspeed, 5, "%s overspeed %.4g rad/s: damping", name, qd);
        Damp(j);
      }
    }
  }
  for (int b = 0; b < intervention::kCount; ++b) {
    if (interventions_ & (1u << b)) ++counters_.periods_with[b];
  }
  return out_;
}

}  // namespace skate::hal
