#pragma once
// The host's CSV logs (sensors, estimate, plan, commands), written by a background thread so
// the control loop never does I/O: the loop copies a fixed-size record into a single-producer
// single-consumer ring (no allocation, no lock) and the writer thread formats and writes it.
// A full ring is counted, never waited on; the count is reported at the end (sized so that it
// stays zero: the writer drains every 10 ms). The columns are the log schema's
// (skate/evaluation/log_schema.h: sensors, estimate, plan, commands, timing).

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "skate/types.h"

namespace skate::runtime {

struct LogRecord {
  std::int64_t step{0};
  double time{0.0};
  int num_joints{0}, num_legs{0};
  // sensors
  std::array<double, kMaxJoints> q{}, qd{}, tau{};
  std::array<double, 4> imu_q{};  // w x y z
  std::array<double, 3> imu_w{}, imu_a{};
  std::uint32_t wheel_encoders{0};  // bit i: leg i has an encoder
  std::array<double, kMaxLegs> wheel_angle{};
  std::uint64_t odometry_sequence{0};
  double odometry_time{0.0};
  std::array<double, 3> odometry_v{};
  std::array<double, 9> odometry_cov{};  // row-major
  // estimate
  std::array<double, 3> p_est{}, v_est{}, w_est{};
  std::array<double, 4> q_est{};
  std::array<double, 3> terrain_n{};
  double terrain_offset{0.0};
  std::array<std::uint8_t, kMaxLegs> contact{};
  // plan
  std::array<double, 3> p_ref_C{}, v_ref_C{};
  std::array<double, 4> q_ref_CB{};
  std::array<std::uint8_t, kMaxLegs> phase{};
  std::array<std::array<double, 3>, kMaxLegs> p_BWi_C{};
  // command
  std::array<std::uint8_t, kMaxJoints> mode{};
  std::array<double, kMaxJoints> tau_ff{}, q_d{};
  // operator
  double v_forward{0.0}, v_lateral{0.0}, yaw_rate{0.0};
  std::uint8_t skate_mode{0};
  // timing (not deterministic; kept out of the deterministic files)
  double compute_time{0.0};
};

class HostLog {
 public:
  // Opens sensors.csv, estimate.csv, plan.csv, commands.csv, timing.csv in `directory`
  // (created when missing). Throws std::runtime_error naming the file that cannot be opened.
  HostLog(const std::string& directory, const std::vector<std::string>& joint_names,
          const std::vector<std::string>& leg_names);
  ~HostLog();  // drains and closes
  HostLog(const HostLog&) = delete;
  HostLog& operator=(const HostLog&) = delete;

  // Real-time: copies into the ring; false (and counted) when full.
  bool Push(const LogRecord& record);
  std::uint64_t dropped() const { return dropped_.load(); }
  std::uint64_t written() const { return written_; }
  // Stops the writer after draining everything pushed so far. Throws std::runtime_error naming
  // the file when a write or the close failed (a full disk): a log with a hole is an error.
  void Close();

 private:
  void Run();
  void Write(const LogRecord& r);

  static constexpr std::size_t kCapacity = 1 << 14;
  std::unique_ptr<LogRecord[]> ring_;
  std::atomic<std::size_t> head_{0}, tail_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<bool> stop_{false};
  std::uint64_t written_{0};
  std::string directory_;
  std::FILE* sensors_{nullptr};
  std::FILE* estimate_{nullptr};
  std::FILE* plan_{nullptr};
  std::FILE* commands_{nullptr};
  std::FILE* timing_{nullptr};
  std::string row_;  // the writer thread's row being formatted (reserved: no allocation)
  std::thread writer_;
};

}  // namespace skate::runtime
