#include "skate/transport/mapping.h"

#include <algorithm>
#include <cstring>
#include <tuple>
#include <type_traits>

namespace skate::transport {

static_assert(kMaxJoints == msg::kMaxJoints, "skate/capacities.h and skate_msgs.idl disagree");
static_assert(kMaxLegs == msg::kMaxLegs, "skate/capacities.h and skate_msgs.idl disagree");
static_assert(kMaxSubsteps == msg::kMaxSubsteps, "skate/capacities.h and skate_msgs.idl disagree");
static_assert(kMaxText == msg::kMaxText, "skate/capacities.h and skate_msgs.idl disagree");
// The IDL spells array bounds as literals (see skate_msgs.idl); they must equal the constants.
template <class Array>
constexpr int kSize = static_cast<int>(std::tuple_size_v<std::remove_cvref_t<Array>>);
static_assert(kSize<decltype(msg::RobotSensors{}.q())> == kMaxJoints);
static_assert(kSize<decltype(msg::RobotSensors{}.qd())> == kMaxJoints);
static_assert(kSize<decltype(msg::RobotSensors{}.tau())> == kMaxJoints);
static_assert(kSize<decltype(msg::RobotSensors{}.wheel_angle())> == kMaxLegs);
static_assert(kSize<decltype(msg::JointCommand{}.mode())> == kMaxJoints);
static_assert(kSize<decltype(msg::JointCommand{}.tau_ff())> == kMaxJoints);
static_assert(kSize<decltype(msg::JointCommand{}.q_d())> == kMaxJoints);
static_assert(kSize<decltype(msg::JointCommand{}.qd_d())> == kMaxJoints);
static_assert(kSize<decltype(msg::JointCommand{}.kp())> == kMaxJoints);
static_assert(kSize<decltype(msg::JointCommand{}.kd())> == kMaxJoints);
static_assert(kSize<decltype(msg::GroundTruth{}.in_contact())> == kMaxLegs);
static_assert(kSize<decltype(msg::GroundTruth{}.f_Wi_I())> == kMaxLegs);
static_assert(kSize<decltype(msg::GroundTruth{}.tau_applied())> == kMaxSubsteps);
static_assert(kSize<decltype(msg::GroundTruth{}.tau_applied()[0])> == kMaxJoints);
static_assert(kSize<decltype(msg::GroundTruth{}.qd())> == kMaxSubsteps);
static_assert(kSize<decltype(msg::GroundTruth{}.qd()[0])> == kMaxJoints);
static_assert(kSize<decltype(msg::ControllerStatus{}.fault())> == kMaxText);
static_assert(kSize<decltype(msg::ControllerStatus{}.leg_phase())> == kMaxLegs);
static_assert(kSize<decltype(msg::ControllerStatus{}.in_contact())> == kMaxLegs);
static_assert(kSize<decltype(msg::HalStatus{}.reason())> == kMaxText);
static_assert(static_cast<int>(JointMode::kOff) == msg::kJointModeOff);
static_assert(static_cast<int>(JointMode::kTorque) == msg::kJointModeTorque);
static_assert(static_cast<int>(JointMode::kPositionVelocity) == msg::kJointModePositionVelocity);
static_assert(static_cast<int>(JointMode::kDamping) == msg::kJointModeDamping);

namespace internal {
namespace {

template <size_t N>
void CopyIn(const Eigen::VectorXd& v, std::array<double, N>* out) {
  const auto n = static_cast<size_t>(v.size());
  std::copy(v.data(), v.data() + n, out->begin());
  std::fill(out->begin() + static_cast<std::ptrdiff_t>(n), out->end(), 0.0);
}

template <size_t N>
void CopyOut(const std::array<double, N>& in, int n, Eigen::VectorXd* out) {
  // Resizing allocates; only when the joint count changes, never in a steady loop.
  if (out->size() != n) out->resize(n);
  std::copy(in.begin(), in.begin() + n, out->data());
}

void Set(const Eigen::Vector3d& v, msg::Vector3* out) {
  out->x(v.x());
  out->y(v.y());
  out->z(v.z());
}
Eigen::Vector3d Get(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

void Set(const Eigen::Quaterniond& q, msg::Quaternion* out) {
  out->w(q.w());
  out->x(q.x());
  out->y(q.y());
  out->z(q.z());
}
// Copied as is, not normalized: the transport must not change what the sender measured.
Eigen::Quaterniond Get(const msg::Quaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

void Set(const Eigen::Vector3d& v, geometry_msgs::msg::dds_::Vector3_* out) {
  out->x(v.x());
  out->y(v.y());
  out->z(v.z());
}
Eigen::Vector3d Get(const geometry_msgs::msg::dds_::Vector3_& v) { return {v.x(), v.y(), v.z()}; }

// Copies a NUL-terminated text, always terminating the destination.
void CopyText(const std::array<char, kMaxText>& in, std::array<char, kMaxText>* out) {
  const auto* end = std::find(in.begin(), in.end() - 1, '\0');
  std::fill(std::copy(in.begin(), end, out->begin()), out->end(), '\0');
}

bool ValidCount(std::uint32_t n, int max) { return n <= static_cast<std::uint32_t>(max); }

}  // namespace
}  // namespace internal

using internal::Get;
using internal::Set;

bool ToDds(const SensorFrame& in, msg::RobotSensors* out) {
  const auto n = in.q.size();
  if (n > kMaxJoints || in.qd.size() != n || in.tau.size() != n) return false;
  out->step(in.step);
  out->time(in.time);
  out->num_joints(static_cast<std::uint32_t>(n));
  internal::CopyIn(in.q, &out->q());
  internal::CopyIn(in.qd, &out->qd());
  internal::CopyIn(in.tau, &out->tau());
  Set(in.imu.q_IB, &out->imu_q_IB());
  Set(in.imu.w_IB_B, &out->imu_w_IB_B());
  Set(in.imu.a_IB_B, &out->imu_a_IB_B());
  out->wheel_encoder_present(in.wheel_encoders.present);
  std::copy(in.wheel_encoders.angle.begin(), in.wheel_encoders.angle.end(),
            out->wheel_angle().begin());
  return true;
}

bool FromDds(const msg::RobotSensors& in, SensorFrame* out) {
  if (!internal::ValidCount(in.num_joints(), kMaxJoints)) return false;
  const int n = static_cast<int>(in.num_joints());
  out->step = in.step();
  out->time = in.time();
  internal::CopyOut(in.q(), n, &out->q);
  internal::CopyOut(in.qd(), n, &out->qd);
  internal::CopyOut(in.tau(), n, &out->tau);
  out->imu.q_IB = Get(in.imu_q_IB());
  out->imu.w_IB_B = Get(in.imu_w_IB_B());
  out->imu.a_IB_B = Get(in.imu_a_IB_B());
  // Bits beyond the legs a frame can carry are not readings.
  out->wheel_encoders.present = in.wheel_encoder_present() & ((1u << kMaxLegs) - 1u);
  std::copy(in.wheel_angle().begin(), in.wheel_angle().end(), out->wheel_encoders.angle.begin());
  return true;
}

bool ToDds(const OdometryInput& in, msg::Odometry* out) {
  out->time(in.time);
  Set(in.v_IB_B, &out->v_IB_B());
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out->cov_B()[static_cast<size_t>(3 * r + c)] = in.cov_B(r, c);
  }
  return true;
}

bool FromDds(const msg::Odometry& in, OdometryInput* out) {
  out->time = in.time();
  out->v_IB_B = Get(in.v_IB_B());
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out->cov_B(r, c) = in.cov_B()[static_cast<size_t>(3 * r + c)];
  }
  return true;
}

bool ToDds(const JointCommand& in, msg::JointCommand* out) {
  const auto n = in.tau_ff.size();
  if (n > kMaxJoints || static_cast<Eigen::Index>(in.mode.size()) != n || in.q_d.size() != n ||
      in.qd_d.size() != n || in.kp.size() != n || in.kd.size() != n) {
    return false;
  }
  out->step(in.step);
  out->num_joints(static_cast<std::uint32_t>(n));
  auto& mode = out->mode();
  std::transform(in.mode.begin(), in.mode.end(), mode.begin(),
                 [](JointMode m) { return static_cast<std::uint8_t>(m); });
  std::fill(mode.begin() + n, mode.end(), msg::kJointModeOff);
  internal::CopyIn(in.tau_ff, &out->tau_ff());
  internal::CopyIn(in.q_d, &out->q_d());
  internal::CopyIn(in.qd_d, &out->qd_d());
  internal::CopyIn(in.kp, &out->kp());
  internal::CopyIn(in.kd, &out->kd());
  out->wheel_lock(in.wheel_lock);
  return true;
}

bool FromDds(const msg::JointCommand& in, JointCommand* out) {
  if (!internal::ValidCount(in.num_joints(), kMaxJoints)) return false;
  const int n = static_cast<int>(in.num_joints());
  const auto& mode = in.mode();
  // An unknown mode is refused here rather than passed on as an out-of-range enum: the HAL
  // would otherwise have to guess what the host meant.
  if (std::any_of(mode.begin(), mode.begin() + n,
                  [](std::uint8_t m) { return m > msg::kJointModeDamping; })) {
    return false;
  }
  if ((in.wheel_lock() >> kMaxLegs) != 0) return false;  // a lock on a leg no robot has
  out->step = in.step();
  out->wheel_lock = in.wheel_lock();
  if (static_cast<int>(out->mode.size()) != n) out->mode.resize(static_cast<size_t>(n));
  std::transform(mode.begin(), mode.begin() + n, out->mode.begin(),
                 [](std::uint8_t m) { return static_cast<JointMode>(m); });
  internal::CopyOut(in.tau_ff(), n, &out->tau_ff);
  internal::CopyOut(in.q_d(), n, &out->q_d);
  internal::CopyOut(in.qd_d(), n, &out->qd_d);
  internal::CopyOut(in.kp(), n, &out->kp);
  internal::CopyOut(in.kd(), n, &out->kd);
  return true;
}

bool ToDds(const GroundTruth& in, msg::GroundTruth* out) {
  if (in.num_legs < 0 || in.num_legs > kMaxLegs || in.num_joints < 0 ||
      in.num_joints > kMaxJoints || in.num_substeps < 0 || in.num_substeps > kMaxSubsteps) {
    return false;
  }
  out->step(in.step);
  out->time(in.time);
  Set(in.p_IB_I, &out->p_IB_I());
  Set(in.q_IB, &out->q_IB());
  Set(in.v_IB_I, &out->v_IB_I());
  Set(in.w_IB_I, &out->w_IB_I());
  out->num_legs(static_cast<std::uint32_t>(in.num_legs));
  for (int i = 0; i < kMaxLegs; ++i) {
    const bool used = i < in.num_legs;
    out->in_contact()[i] = used && in.in_contact[i];
    Set(used ? in.f_Wi_I[i] : Eigen::Vector3d::Zero(), &out->f_Wi_I()[i]);
  }
  out->num_joints(static_cast<std::uint32_t>(in.num_joints));
  out->num_substeps(static_cast<std::uint32_t>(in.num_substeps));
  for (int s = 0; s < kMaxSubsteps; ++s) {
    for (int j = 0; j < kMaxJoints; ++j) {
      const bool used = s < in.num_substeps && j < in.num_joints;
      out->tau_applied()[s][j] = used ? in.tau_applied[s][j] : 0.0;
      out->qd()[s][j] = used ? in.qd[s][j] : 0.0;
    }
  }
  return true;
}

bool FromDds(const msg::GroundTruth& in, GroundTruth* out) {
  if (!internal::ValidCount(in.num_legs(), kMaxLegs) ||
      !internal::ValidCount(in.num_joints(), kMaxJoints) ||
      !internal::ValidCount(in.num_substeps(), kMaxSubsteps)) {
    return false;
  }
  out->step = in.step();
  out->time = in.time();
  out->p_IB_I = Get(in.p_IB_I());
  out->q_IB = Get(in.q_IB());
  out->v_IB_I = Get(in.v_IB_I());
  out->w_IB_I = Get(in.w_IB_I());
  out->num_legs = static_cast<int>(in.num_legs());
  for (int i = 0; i < kMaxLegs; ++i) {
    out->in_contact[i] = in.in_contact()[i];
    out->f_Wi_I[i] = Get(in.f_Wi_I()[i]);
  }
  out->num_joints = static_cast<int>(in.num_joints());
  out->num_substeps = static_cast<int>(in.num_substeps());
  out->tau_applied = in.tau_applied();
  out->qd = in.qd();
  return true;
}

bool ToDds(const ControllerStatus& in, msg::ControllerStatus* out) {
  if (in.num_legs < 0 || in.num_legs > kMaxLegs) return false;
  out->step(in.step);
  out->time(in.time);
  out->state(in.state);
  internal::CopyText(in.fault, &out->fault());
  out->num_legs(static_cast<std::uint32_t>(in.num_legs));
  for (int i = 0; i < kMaxLegs; ++i) {
    const bool used = i < in.num_legs;
    out->leg_phase()[i] = used ? static_cast<std::uint8_t>(in.leg_phase[i]) : 0;
    out->in_contact()[i] = used && in.in_contact[i];
  }
  Set(in.p_IB_I, &out->p_IB_I());
  Set(in.v_IB_I, &out->v_IB_I());
  out->loop_time_p50(in.loop_time_p50);
  out->loop_time_p99(in.loop_time_p99);
  out->loop_time_max(in.loop_time_max);
  out->overruns(in.overruns);
  out->mode(static_cast<std::uint8_t>(in.mode));
  out->mode_automatic(in.mode_automatic);
  out->mode_changes(in.mode_changes);
  return true;
}

bool FromDds(const msg::ControllerStatus& in, ControllerStatus* out) {
  if (!internal::ValidCount(in.num_legs(), kMaxLegs)) return false;
  for (std::uint32_t i = 0; i < in.num_legs(); ++i) {
    if (in.leg_phase()[i] > static_cast<std::uint8_t>(LegPhase::kSwing)) return false;
  }
  out->step = in.step();
  out->time = in.time();
  out->state = in.state();
  internal::CopyText(in.fault(), &out->fault);
  out->num_legs = static_cast<int>(in.num_legs());
  for (int i = 0; i < kMaxLegs; ++i) {
    out->leg_phase[i] = static_cast<LegPhase>(i < out->num_legs ? in.leg_phase()[i] : 0);
    out->in_contact[i] = in.in_contact()[i];
  }
  out->p_IB_I = Get(in.p_IB_I());
  out->v_IB_I = Get(in.v_IB_I());
  out->loop_time_p50 = in.loop_time_p50();
  out->loop_time_p99 = in.loop_time_p99();
  out->loop_time_max = in.loop_time_max();
  out->overruns = in.overruns();
  if (in.mode() > static_cast<std::uint8_t>(SkateMode::kWalk)) return false;
  out->mode = static_cast<SkateMode>(in.mode());
  out->mode_automatic = in.mode_automatic();
  out->mode_changes = in.mode_changes();
  return true;
}

bool ToDds(const HalStatus& in, msg::HalStatus* out) {
  out->step(in.step);
  out->state(in.state);
  out->estop_latched(in.estop_latched);
  out->motors_off(in.motors_off);
  internal::CopyText(in.reason, &out->reason());
  return true;
}

bool FromDds(const msg::HalStatus& in, HalStatus* out) {
  out->step = in.step();
  out->state = in.state();
  out->estop_latched = in.estop_latched();
  out->motors_off = in.motors_off();
  internal::CopyText(in.reason(), &out->reason);
  return true;
}

bool ToDds(const EStop& in, msg::EStop* out) {
  out->seq(in.seq);
  out->engage(in.engage);
  return true;
}

bool FromDds(const msg::EStop& in, EStop* out) {
  out->seq = in.seq();
  out->engage = in.engage();
  return true;
}

bool ToDds(const ModeRequest& in, msg::SkateModeRequest* out) {
  out->mode(static_cast<std::uint8_t>(in.mode));
  out->seq(in.seq);
  out->automatic(in.automatic);
  return true;
}

bool FromDds(const msg::SkateModeRequest& in, ModeRequest* out) {
  if (in.mode() > static_cast<std::uint8_t>(SkateMode::kWalk)) return false;
  out->mode = static_cast<SkateMode>(in.mode());
  out->seq = in.seq();
  out->automatic = in.automatic();
  return true;
}

bool ToDds(const Twist& in, geometry_msgs::msg::dds_::Twist_* out) {
  Set(in.linear, &out->linear());
  Set(in.angular, &out->angular());
  return true;
}

bool FromDds(const geometry_msgs::msg::dds_::Twist_& in, Twist* out) {
  out->linear = Get(in.linear());
  out->angular = Get(in.angular());
  return true;
}

// ---- ROS 2 types --------------------------------------------------------------------------

namespace internal {
namespace {

void Set(const RosTime& t, builtin_interfaces::msg::dds_::Time_* out) {
  out->sec(t.sec);
  out->nanosec(t.nanosec);
}
void SetPoint(const Eigen::Vector3d& v, geometry_msgs::msg::dds_::Point_* out) {
  out->x(v.x());
  out->y(v.y());
  out->z(v.z());
}
void Set(const Eigen::Quaterniond& q, geometry_msgs::msg::dds_::Quaternion_* out) {
  out->x(q.x());
  out->y(q.y());
  out->z(q.z());
  out->w(q.w());
}
// Row-major, as ROS's float64[N*N] covariances.
template <int N>
void SetRowMajor(const Eigen::Matrix<double, N, N>& m, std::array<double, N * N>* out) {
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) (*out)[static_cast<size_t>(r * N + c)] = m(r, c);
  }
}
RosTime Get(const builtin_interfaces::msg::dds_::Time_& t) { return {t.sec(), t.nanosec()}; }
Eigen::Vector3d GetPoint(const geometry_msgs::msg::dds_::Point_& p) {
  return {p.x(), p.y(), p.z()};
}
Eigen::Quaterniond Get(const geometry_msgs::msg::dds_::Quaternion_& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
template <int N>
Eigen::Matrix<double, N, N> GetRowMajor(const std::array<double, N * N>& in) {
  Eigen::Matrix<double, N, N> m;
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) m(r, c) = in[static_cast<size_t>(r * N + c)];
  }
  return m;
}
// Assigns in place: equal contents reuse the string's storage.
void SetString(const std::string& in, std::string* out) {
  if (*out != in) *out = in;
}

}  // namespace
}  // namespace internal

bool ToDds(const ModeText& in, std_msgs::msg::dds_::String_* out) {
  out->data(std::string(in.text.data(), strnlen(in.text.data(), in.text.size())));
  return true;
}

bool FromDds(const std_msgs::msg::dds_::String_& in, ModeText* out) {
  if (in.data().size() >= out->text.size()) return false;
  std::fill(std::copy(in.data().begin(), in.data().end(), out->text.begin()), out->text.end(),
            '\0');
  return true;
}

bool ToDds(const Ros2Odometry& in, nav_msgs::msg::dds_::Odometry_* out) {
  internal::Set(in.stamp, &out->header().stamp());
  internal::SetString(in.frame_id, &out->header().frame_id());
  internal::SetString(in.child_frame_id, &out->child_frame_id());
  internal::SetPoint(in.p_IB_I, &out->pose().pose().position());
  internal::Set(in.q_IB, &out->pose().pose().orientation());
  internal::SetRowMajor<6>(in.pose_covariance, &out->pose().covariance());
  Set(in.v_IB_B, &out->twist().twist().linear());
  Set(in.w_IB_B, &out->twist().twist().angular());
  internal::SetRowMajor<6>(in.twist_covariance, &out->twist().covariance());
  return true;
}

bool FromDds(const nav_msgs::msg::dds_::Odometry_& in, Ros2Odometry* out) {
  out->stamp = internal::Get(in.header().stamp());
  out->frame_id = in.header().frame_id();
  out->child_frame_id = in.child_frame_id();
  out->p_IB_I = internal::GetPoint(in.pose().pose().position());
  out->q_IB = internal::Get(in.pose().pose().orientation());
  out->pose_covariance = internal::GetRowMajor<6>(in.pose().covariance());
  out->v_IB_B = Get(in.twist().twist().linear());
  out->w_IB_B = Get(in.twist().twist().angular());
  out->twist_covariance = internal::GetRowMajor<6>(in.twist().covariance());
  return true;
}

bool ToDds(const Ros2JointState& in, sensor_msgs::msg::dds_::JointState_* out) {
  const size_t n = in.name.size();
  if (in.position.size() != n || in.velocity.size() != n || in.effort.size() != n) return false;
  internal::Set(in.stamp, &out->header().stamp());
  out->header().frame_id().clear();
  out->name().resize(n);
  for (size_t i = 0; i < n; ++i) internal::SetString(in.name[i], &out->name()[i]);
  out->position() = in.position;
  out->velocity() = in.velocity;
  out->effort() = in.effort;
  return true;
}

bool FromDds(const sensor_msgs::msg::dds_::JointState_& in, Ros2JointState* out) {
  const size_t n = in.name().size();
  if (in.position().size() != n || in.velocity().size() != n || in.effort().size() != n) {
    return false;
  }
  out->stamp = internal::Get(in.header().stamp());
  out->name = in.name();
  out->position = in.position();
  out->velocity = in.velocity();
  out->effort = in.effort();
  return true;
}

bool ToDds(const Ros2Tf& in, tf2_msgs::msg::dds_::TFMessage_* out) {
  out->transforms().resize(in.transforms.size());
  for (size_t i = 0; i < in.transforms.size(); ++i) {
    const Ros2Transform& t = in.transforms[i];
    geometry_msgs::msg::dds_::TransformStamped_& o = out->transforms()[i];
    internal::Set(in.stamp, &o.header().stamp());
    internal::SetString(t.parent, &o.header().frame_id());
    internal::SetString(t.child, &o.child_frame_id());
    Set(t.p_PC_P, &o.transform().translation());
    internal::Set(t.q_PC, &o.transform().rotation());
  }
  return true;
}

bool FromDds(const tf2_msgs::msg::dds_::TFMessage_& in, Ros2Tf* out) {
  out->transforms.resize(in.transforms().size());
  for (size_t i = 0; i < in.transforms().size(); ++i) {
    const geometry_msgs::msg::dds_::TransformStamped_& t = in.transforms()[i];
    if (i == 0) out->stamp = internal::Get(t.header().stamp());
    out->transforms[i].parent = t.header().frame_id();
    out->transforms[i].child = t.child_frame_id();
    out->transforms[i].p_PC_P = Get(t.transform().translation());
    out->transforms[i].q_PC = internal::Get(t.transform().rotation());
  }
  return true;
}

bool ToDds(const Ros2Imu& in, sensor_msgs::msg::dds_::Imu_* out) {
  internal::Set(in.stamp, &out->header().stamp());
  internal::SetString(in.frame_id, &out->header().frame_id());
  internal::Set(in.orientation, &out->orientation());
  internal::SetRowMajor<3>(in.orientation_covariance, &out->orientation_covariance());
  Set(in.angular_velocity, &out->angular_velocity());
  internal::SetRowMajor<3>(in.angular_velocity_covariance, &out->angular_velocity_covariance());
  Set(in.linear_acceleration, &out->linear_acceleration());
  internal::SetRowMajor<3>(in.linear_acceleration_covariance,
                           &out->linear_acceleration_covariance());
  return true;
}

bool FromDds(const sensor_msgs::msg::dds_::Imu_& in, Ros2Imu* out) {
  out->stamp = internal::Get(in.header().stamp());
  out->frame_id = in.header().frame_id();
  out->orientation = internal::Get(in.orientation());
  out->orientation_covariance = internal::GetRowMajor<3>(in.orientation_covariance());
  out->angular_velocity = Get(in.angular_velocity());
  out->angular_velocity_covariance = internal::GetRowMajor<3>(in.angular_velocity_covariance());
  out->linear_acceleration = Get(in.linear_acceleration());
  out->linear_acceleration_covariance =
      internal::GetRowMajor<3>(in.linear_acceleration_covariance());
  return true;
}

}  // namespace skate::transport
