// What a ROS 2 machine sees of the robot, with nothing of Skate but the IDL-generated ROS 2
// types: plain Fast DDS readers on the DDS topics rt/odom, rt/joint_states, rt/tf and rt/imu
// (ROS 2's /odom, /joint_states, /tf, /imu) with the QoS a ROS 2 subscriber asks for (default
// RELIABLE for the first three, SensorDataQoS BEST_EFFORT for the IMU). The participant stays on
// 127.0.0.1 (UDP only, unicast discovery), as the tests require.
//
//   ros2_state_subscriber --domain D --seconds S --odom-csv FILE
//
// Prints per topic: samples, the rate over the time they arrived (wall clock) and the rate of
// their header stamps (robot time); the first message's frame names (tf, joint_states, imu);
// writes every odometry sample (stamp, pose, twist, covariance diagonals) to the CSV.
// Exit: 0 when every topic was received, 1 otherwise, 2 bad arguments.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "loopback_participant.h"
#include "ros2_msgsPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

double Stamp(const builtin_interfaces::msg::dds_::Time_& t) { return t.sec() + 1e-9 * t.nanosec(); }

struct Counter {
  long count{0};
  double first_wall{0}, last_wall{0}, first_stamp{0}, last_stamp{0};
  bool monotonic{true};
  void Add(double wall, double stamp) {
    if (count == 0) {
      first_wall = wall;
      first_stamp = stamp;
    } else if (stamp <= last_stamp) {
      monotonic = false;
    }
    last_wall = wall;
    last_stamp = stamp;
    ++count;
  }
  void Print(const char* topic) const {
    const double wall_rate = count > 1 ? (count - 1) / (last_wall - first_wall) : 0.0;
    const double stamp_rate = count > 1 ? (count - 1) / (last_stamp - first_stamp) : 0.0;
    std::printf("topic %s count %ld wall_rate %.2f stamp_rate %.2f stamps %s\n", topic, count,
                wall_rate, stamp_rate, monotonic ? "increasing" : "NOT-increasing");
  }
};

template <class Support>
fdds::DataReader* MakeReader(fdds::DomainParticipant* p, fdds::Subscriber* sub, const char* topic,
                             bool best_effort, int depth) {
  fdds::TypeSupport type(new Support());
  type.register_type(p);
  fdds::Topic* t = p->create_topic(topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind =
      best_effort ? fdds::BEST_EFFORT_RELIABILITY_QOS : fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  std::printf("reader %s type %s %s\n", topic, type.get_type_name().c_str(),
              best_effort ? "BEST_EFFORT" : "RELIABLE");
  return sub->create_datareader(t, q);
}

}  // namespace

int main(int argc, char** argv) {
  int domain = -1;
  double seconds = 5.0;
  std::string csv_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else if (k == "--seconds") {
      seconds = std::atof(argv[i + 1]);
    } else if (k == "--odom-csv") {
      csv_path = argv[i + 1];
    } else {
      std::fprintf(stderr, "ros2_state_subscriber: bad argument %s\n", k.c_str());
      return 2;
    }
  }
  if (domain < 0 || domain > 232 || csv_path.empty() || !(seconds > 0 && seconds < 600)) {
    std::fprintf(stderr, "usage: ros2_state_subscriber --domain D --seconds S --odom-csv FILE\n");
    return 2;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p =
      skate::test::MakeLoopbackParticipant(domain, "ros2_state_subscriber");
  if (p == nullptr) return 1;
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataReader* odom =
      MakeReader<nav_msgs::msg::dds_::Odometry_PubSubType>(p, sub, "rt/odom", false, 10);
  fdds::DataReader* joints = MakeReader<sensor_msgs::msg::dds_::JointState_PubSubType>(
      p, sub, "rt/joint_states", false, 10);
  fdds::DataReader* tf =
      MakeReader<tf2_msgs::msg::dds_::TFMessage_PubSubType>(p, sub, "rt/tf", false, 100);
  fdds::DataReader* imu =
      MakeReader<sensor_msgs::msg::dds_::Imu_PubSubType>(p, sub, "rt/imu", true, 5);
  if (!odom || !joints || !tf || !imu) return 1;

  std::FILE* csv = std::fopen(csv_path.c_str(), "w");
  if (csv == nullptr) return 1;
  std::fprintf(csv,
               "stamp,x,y,z,qw,qx,qy,qz,vx_B,vy_B,vz_B,wz_B,var_x,var_y,var_yaw,var_vx,var_vy,"
               "frame_id,child_frame_id\n");
  nav_msgs::msg::dds_::Odometry_ o;
  sensor_msgs::msg::dds_::JointState_ j;
  tf2_msgs::msg::dds_::TFMessage_ t;
  sensor_msgs::msg::dds_::Imu_ m;
  fdds::SampleInfo info;
  Counter c_odom, c_joints, c_tf, c_imu;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  using RC = eprosima::fastrtps::types::ReturnCode_t;
  while (Clock::now() < end) {
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    while (odom->take_next_sample(&o, &info) == RC::RETCODE_OK) {
      if (!info.valid_data) continue;
      c_odom.Add(wall, Stamp(o.header().stamp()));
      const auto& pp = o.pose().pose();
      const auto& tw = o.twist().twist();
      std::fprintf(csv,
                   "%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%."
                   "6g,%.6g,%s,%s\n",
                   Stamp(o.header().stamp()), pp.position().x(), pp.position().y(),
                   pp.position().z(), pp.orientation().w(), pp.orientation().x(),
                   pp.orientation().y(), pp.orientation().z(), tw.linear().x(), tw.linear().y(),
                   tw.linear().z(), tw.angular().z(), o.pose().covariance()[0],
                   o.pose().covariance()[7], o.pose().covariance()[35], o.twist().covariance()[0],
                   o.twist().covariance()[7], o.header().frame_id().c_str(),
                   o.child_frame_id().c_str());
    }
    while (joints->take_next_sample(&j, &info) == RC::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (c_joints.count == 0) {
        std::printf("joint_states names %zu first %s sizes %zu %zu %zu\n", j.name().size(),
                    j.name().empty() ? "-" : j.name().front().c_str(), j.position().size(),
                    j.velocity().size(), j.effort().size());
      }
      c_joints.Add(wall, Stamp(j.header().stamp()));
    }
    while (tf->take_next_sample(&t, &info) == RC::RETCODE_OK) {
      if (!info.valid_data || t.transforms().empty()) continue;
      if (c_tf.count == 0) {
        for (const auto& x : t.transforms()) {
          std::printf("tf %s -> %s\n", x.header().frame_id().c_str(), x.child_frame_id().c_str());
        }
      }
      c_tf.Add(wall, Stamp(t.transforms().front().header().stamp()));
    }
    while (imu->take_next_sample(&m, &info) == RC::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (c_imu.count == 0) {
        std::printf("imu frame %s gyro variance %.3g accel variance %.3g\n",
                    m.header().frame_id().c_str(), m.angular_velocity_covariance()[0],
                    m.linear_acceleration_covariance()[0]);
      }
      c_imu.Add(wall, Stamp(m.header().stamp()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::fclose(csv);
  c_odom.Print("rt/odom");
  c_joints.Print("rt/joint_states");
  c_tf.Print("rt/tf");
  c_imu.Print("rt/imu");
  p->delete_contained_entities();
  factory->delete_participant(p);
  return c_odom.count > 0 && c_joints.count > 0 && c_tf.count > 0 && c_imu.count > 0 ? 0 : 1;
}
