#pragma once
// What a ROS 2 machine sees of the robot, from the host: the estimate as nav_msgs/Odometry on
// rt/odom (with its covariance), the measured joints as sensor_msgs/JointState on
// rt/joint_states, tf2_msgs/TFMessage on rt/tf (odom -> base, then each joint's parent link ->
// child link and each fixed frame, as the URDF names them) and the IMU as sensor_msgs/Imu on
// rt/imu; stamps are robot time. Only what the robot itself knows: never ground truth.
//
// Real time: the control loop's Observe copies the tick's state into a seqlock (no allocation,
// no lock, no system call); a thread of its own turns the newest state into the ROS messages,
// allocated at construction, at each topic's rate in robot time (<ros2> in the robot config),
// and publishes them. QoS: docs/ros2.md (ROS 2's own conventions per topic).

#include <atomic>
#include <cstdint>
#include <thread>

#include "skate/config/robot_config.h"
#include "skate/model/robot_model.h"
#include "skate/runtime/controller_node.h"
#include "skate/transport/endpoint.h"
#include "skate/transport/messages.h"

namespace skate::runtime {

namespace internal {
// One tick's state, trivially copyable (the seqlock copies it as bytes).
struct Ros2Snapshot {
  std::int64_t step{-1};
  double time{0.0};
  double p_IB_I[3]{}, q_IB[4]{1, 0, 0, 0}, v_IB_I[3]{}, w_IB_I[3]{};  // q: w x y z
  double pose_covariance[36]{}, twist_covariance[36]{};
  int num_joints{0};
  double q[kMaxJoints]{}, qd[kMaxJoints]{}, tau[kMaxJoints]{};
  double imu_q[4]{1, 0, 0, 0}, imu_w[3]{}, imu_a[3]{};
};
}  // namespace internal

class Ros2StatePublisher final : public StateTap {
 public:
  // `model` must outlive this. Starts the publishing thread; throws std::runtime_error when the
  // robot has more joints than the snapshot holds.
  Ros2StatePublisher(transport::Participant& participant, const RobotModel& model,
                     const RobotConfig& config);
  ~Ros2StatePublisher() override;  // stops the thread
  Ros2StatePublisher(const Ros2StatePublisher&) = delete;
  Ros2StatePublisher& operator=(const Ros2StatePublisher&) = delete;

  void Observe(const SensorFrame& sensors, const ControlLoop& loop) noexcept override;

  std::uint64_t published(int topic) const { return published_[topic].load(); }  // 0..3

 private:
  void Run();
  bool Read(internal::Ros2Snapshot* out) const;
  void FillOdometry(const internal::Ros2Snapshot& s);
  void FillJointState(const internal::Ros2Snapshot& s);
  void FillTf(const internal::Ros2Snapshot& s);
  void FillImu(const internal::Ros2Snapshot& s);

  const RobotModel& model_;
  Ros2Spec spec_;
  transport::Writer<transport::Ros2Odometry> odom_writer_;
  transport::Writer<transport::Ros2JointState> joints_writer_;
  transport::Writer<transport::Ros2Tf> tf_writer_;
  transport::Writer<transport::Ros2Imu> imu_writer_;
  transport::Ros2Odometry odom_;
  transport::Ros2JointState joints_;
  transport::Ros2Tf tf_;
  transport::Ros2Imu imu_;
  // The seqlock: odd while the control loop writes.
  std::atomic<std::uint64_t> sequence_{0};
  internal::Ros2Snapshot shared_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> published_[4] = {};
  std::thread thread_;
};

}  // namespace skate::runtime
