#include "skate/runtime/ros2_state_publisher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "skate/runtime/control_loop.h"

namespace skate::runtime {
namespace {

template <int N>
void CopyMatrix(const Eigen::Matrix<double, N, N>& m, double* out) {
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) out[r * N + c] = m(r, c);
  }
}

Eigen::Isometry3d JointTransform(const RobotJoint& j, double q) {
  Eigen::Isometry3d X = j.X_PJ;
  X.rotate(Eigen::AngleAxisd(q, j.axis_J));
  return X;
}

enum Topic { kOdom = 0, kJoints = 1, kTf = 2, kImu = 3 };

}  // namespace

Ros2StatePublisher::Ros2StatePublisher(transport::Participant& participant, const RobotModel& model,
                                       const RobotConfig& config)
    : model_(model),
      spec_(config.ros2),
      odom_writer_(participant),
      joints_writer_(participant),
      tf_writer_(participant),
      imu_writer_(participant) {
  const int n = model.num_joints();
  if (n > kMaxJoints) {
    throw std::runtime_error("ROS 2 state: the robot has " + std::to_string(n) +
                             " joints, the snapshot holds " + std::to_string(kMaxJoints));
  }
  const std::string& base = model.bodies().front().link;
  odom_.frame_id = spec_.odom_frame;
  odom_.child_frame_id = base;
  for (const RobotJoint& j : model.joints()) joints_.name.push_back(j.name);
  joints_.position.assign(static_cast<size_t>(n), 0.0);
  joints_.velocity.assign(static_cast<size_t>(n), 0.0);
  joints_.effort.assign(static_cast<size_t>(n), 0.0);
  // odom -> base, each joint's parent link -> child link, each fixed frame on its body.
  tf_.transforms.push_back({spec_.odom_frame, base, {}, {}});
  for (const RobotJoint& j : model.joints()) {
    tf_.transforms.push_back({model.bodies()[static_cast<size_t>(j.parent)].link,
                              model.bodies()[static_cast<size_t>(j.body)].link,
                              {},
                              {}});
  }
  for (const RobotFrame& f : model.frames()) {
    const std::string& parent = model.bodies()[static_cast<size_t>(f.body)].link;
    const bool is_body = std::any_of(model.bodies().begin(), model.bodies().end(),
                                     [&](const RobotBody& b) { return b.link == f.name; });
    if (is_body || f.name == parent) continue;
    tf_.transforms.push_back(
        {parent, f.name, f.X_BkF.translation(), Eigen::Quaterniond(f.X_BkF.linear())});
  }
  // The IMU's numbers as the sensor model gives them (docs/sensors.md): per control-period
  // sample, white noise over the period plus the run's turn-on bias; the AHRS's tilt error from
  // the accelerometer's bias, its yaw unreferenced (drifting, growing with time).
  const ImuSpec& imu = config.sensors.imu;
  const double hz = config.control_hz;
  imu_.frame_id = base;
  imu_.angular_velocity_covariance = (imu.gyro_noise_density * imu.gyro_noise_density * hz +
                                      imu.gyro_turn_on_bias * imu.gyro_turn_on_bias) *
                                     Eigen::Matrix3d::Identity();
  imu_.linear_acceleration_covariance = (imu.accel_noise_density * imu.accel_noise_density * hz +
                                         imu.accel_turn_on_bias * imu.accel_turn_on_bias) *
                                        Eigen::Matrix3d::Identity();
  const double tilt = imu.accel_turn_on_bias / 9.81;
  imu_.orientation_covariance = Eigen::Vector3d(tilt * tilt, tilt * tilt, 0.0).asDiagonal();
  thread_ = std::thread([this] { Run(); });
}

Ros2StatePublisher::~Ros2StatePublisher() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void Ros2StatePublisher::Observe(const SensorFrame& sensors, const ControlLoop& loop) noexcept {
  const RobotState& e = loop.state();
  // Seqlock writer: odd while writing. The reader copies the bytes and retries when the count
  // moved (a torn copy is discarded, never used).
  const std::uint64_t seq = sequence_.load(std::memory_order_relaxed);
  sequence_.store(seq + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  internal::Ros2Snapshot& s = shared_;
  s.step = e.step;
  s.time = e.time;
  for (int i = 0; i < 3; ++i) {
    s.p_IB_I[i] = e.p_IB_I[i];
    s.v_IB_I[i] = e.v_IB_I[i];
    s.w_IB_I[i] = e.w_IB_I[i];
    s.imu_w[i] = sensors.imu.w_IB_B[i];
    s.imu_a[i] = sensors.imu.a_IB_B[i];
  }
  s.q_IB[0] = e.q_IB.w();
  s.q_IB[1] = e.q_IB.x();
  s.q_IB[2] = e.q_IB.y();
  s.q_IB[3] = e.q_IB.z();
  s.imu_q[0] = sensors.imu.q_IB.w();
  s.imu_q[1] = sensors.imu.q_IB.x();
  s.imu_q[2] = sensors.imu.q_IB.y();
  s.imu_q[3] = sensors.imu.q_IB.z();
  CopyMatrix<6>(e.pose_covariance, s.pose_covariance);
  CopyMatrix<6>(e.twist_covariance, s.twist_covariance);
  s.num_joints = static_cast<int>(std::min<Eigen::Index>(sensors.q.size(), kMaxJoints));
  for (int j = 0; j < s.num_joints; ++j) {
    s.q[j] = sensors.q[j];
    s.qd[j] = j < sensors.qd.size() ? sensors.qd[j] : 0.0;
    s.tau[j] = j < sensors.tau.size() ? sensors.tau[j] : 0.0;
  }
  sequence_.store(seq + 2, std::memory_order_release);
}

bool Ros2StatePublisher::Read(internal::Ros2Snapshot* out) const {
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1u) {
      std::this_thread::yield();
      continue;
    }
    std::memcpy(static_cast<void*>(out), &shared_, sizeof(*out));
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) == before) return before != 0;
  }
  return false;
}

void Ros2StatePublisher::FillOdometry(const internal::Ros2Snapshot& s) {
  odom_.stamp = transport::ToRosTime(s.time);
  odom_.p_IB_I = Eigen::Vector3d(s.p_IB_I[0], s.p_IB_I[1], s.p_IB_I[2]);
  odom_.q_IB = Eigen::Quaterniond(s.q_IB[0], s.q_IB[1], s.q_IB[2], s.q_IB[3]);
  const Eigen::Matrix3d R_BI = odom_.q_IB.toRotationMatrix().transpose();
  odom_.v_IB_B = R_BI * Eigen::Vector3d(s.v_IB_I[0], s.v_IB_I[1], s.v_IB_I[2]);
  odom_.w_IB_B = R_BI * Eigen::Vector3d(s.w_IB_I[0], s.w_IB_I[1], s.w_IB_I[2]);
  for (int k = 0; k < 36; ++k) {
    odom_.pose_covariance(k / 6, k % 6) = s.pose_covariance[k];
    odom_.twist_covariance(k / 6, k % 6) = s.twist_covariance[k];
  }
}

void Ros2StatePublisher::FillJointState(const internal::Ros2Snapshot& s) {
  joints_.stamp = transport::ToRosTime(s.time);
  const size_t n = std::min(joints_.name.size(), static_cast<size_t>(s.num_joints));
  for (size_t j = 0; j < n; ++j) {
    joints_.position[j] = s.q[j];
    joints_.velocity[j] = s.qd[j];
    joints_.effort[j] = s.tau[j];
  }
}

void Ros2StatePublisher::FillTf(const internal::Ros2Snapshot& s) {
  tf_.stamp = transport::ToRosTime(s.time);
  tf_.transforms[0].p_PC_P = Eigen::Vector3d(s.p_IB_I[0], s.p_IB_I[1], s.p_IB_I[2]);
  tf_.transforms[0].q_PC = Eigen::Quaterniond(s.q_IB[0], s.q_IB[1], s.q_IB[2], s.q_IB[3]);
  const std::vector<RobotJoint>& joints = model_.joints();
  for (size_t j = 0; j < joints.size() && static_cast<int>(j) < s.num_joints; ++j) {
    const Eigen::Isometry3d X = JointTransform(joints[j], s.q[j]);
    tf_.transforms[j + 1].p_PC_P = X.translation();
    tf_.transforms[j + 1].q_PC = Eigen::Quaterniond(X.linear());
  }
}

void Ros2StatePublisher::FillImu(const internal::Ros2Snapshot& s) {
  imu_.stamp = transport::ToRosTime(s.time);
  imu_.orientation = Eigen::Quaterniond(s.imu_q[0], s.imu_q[1], s.imu_q[2], s.imu_q[3]);
  imu_.angular_velocity = Eigen::Vector3d(s.imu_w[0], s.imu_w[1], s.imu_w[2]);
  imu_.linear_acceleration = Eigen::Vector3d(s.imu_a[0], s.imu_a[1], s.imu_a[2]);
}

void Ros2StatePublisher::Run() {
  const double rates[4] = {spec_.odom_hz, spec_.joint_states_hz, spec_.tf_hz, spec_.imu_hz};
  const double fastest = *std::max_element(std::begin(rates), std::end(rates));
  // Wake twice per period of the fastest topic (wall clock); publish by robot time.
  const auto nap = std::chrono::microseconds(
      std::max<std::int64_t>(500, static_cast<std::int64_t>(0.5e6 / fastest)));
  double last[4] = {-1e9, -1e9, -1e9, -1e9};
  std::int64_t last_step = -1;
  internal::Ros2Snapshot s;
  while (!stop_.load(std::memory_order_relaxed)) {
    std::this_thread::sleep_for(nap);
    if (!Read(&s) || s.step == last_step) continue;
    last_step = s.step;
    for (int k = 0; k < 4; ++k) {
      // Slack for rounding: 400 Hz ticks at 50 Hz publish every 8th tick, not every 9th.
      if (s.time - last[k] < 1.0 / rates[k] - 1e-4 && s.time >= last[k]) continue;
      last[k] = s.time;
      bool ok = false;
      switch (k) {
        case kOdom:
          FillOdometry(s);
          ok = odom_writer_.Publish(odom_);
          break;
        case kJoints:
          FillJointState(s);
          ok = joints_writer_.Publish(joints_);
          break;
        case kTf:
          FillTf(s);
          ok = tf_writer_.Publish(tf_);
          break;
        case kImu:
          FillImu(s);
          ok = imu_writer_.Publish(imu_);
          break;
      }
      if (ok) published_[k].fetch_add(1, std::memory_order_relaxed);
    }
  }
}

}  // namespace skate::runtime
