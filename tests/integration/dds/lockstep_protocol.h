#pragma once
// What the lockstep test peers send each other: sensors that are a pure function of (seed,
// step) and a command that is a pure function of the sensors, so either side can check every
// bit of what it received, and two pairs with different seeds cannot pass each other's data
// off as their own.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "skate/types.h"

namespace skate::transport::test {

inline constexpr int kTestJoints = 12;

inline void FillSensors(int seed, std::int64_t step, SensorFrame* s) {
  s->step = step;
  s->time = static_cast<double>(step) * 0.0025;
  for (int j = 0; j < s->q.size(); ++j) {
    const double x = seed * 10.0 + static_cast<double>(step) * 1e-3 + j;
    s->q[j] = std::sin(x);
    s->qd[j] = std::cos(x);
    s->tau[j] = x;
  }
  s->imu.q_IB = Eigen::Quaterniond(1.0, 1e-3 * seed, 0.0, static_cast<double>(step));
  s->imu.w_IB_B = Eigen::Vector3d(seed, static_cast<double>(step), -1.0);
  s->imu.a_IB_B = Eigen::Vector3d(0.0, 0.0, 9.81 + seed);
}

inline void ComputeCommand(const SensorFrame& s, JointCommand* c) {
  c->step = s.step;
  for (int j = 0; j < s.q.size(); ++j) {
    c->mode[static_cast<size_t>(j)] = static_cast<JointMode>((s.step + j) % 4);
    c->tau_ff[j] = 0.5 * s.q[j] + s.qd[j];
    c->q_d[j] = s.q[j];
    c->qd_d[j] = -s.qd[j];
    c->kp[j] = 100.0 + j + s.imu.w_IB_B.x();
    c->kd[j] = s.tau[j];
  }
}

template <class V>
bool SameBits(const V& a, const V& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

inline bool SameCommand(const JointCommand& a, const JointCommand& b) {
  return a.step == b.step && a.mode == b.mode && SameBits(a.tau_ff, b.tau_ff) &&
         SameBits(a.q_d, b.q_d) && SameBits(a.qd_d, b.qd_d) && SameBits(a.kp, b.kp) &&
         SameBits(a.kd, b.kd);
}

}  // namespace skate::transport::test
