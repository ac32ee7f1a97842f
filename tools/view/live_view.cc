#include "live_view.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include "replay_scene.h"
#include "replay_writer.h"
#include "skate/config/robot_config.h"
#include "skate/config/scenario_config.h"
#include "skate/evaluation/json_file.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"
#include "skate/runtime/stop_signal.h"
#include "skate/sim/world_description.h"
#include "skate/transport/dds_environment.h"
#include "skate/transport/endpoint.h"
#include "skate/transport/messages.h"
#include "skate/transport/participant.h"

// Last: it includes <resolv.h>, whose _res macro breaks Eigen's headers included after it.
#include <httplib.h>  // NOLINT(build/include_order)

namespace skate::view {
namespace {

namespace fs = std::filesystem;
using evaluation::Json;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kKeptFrames = 64;  // a client that falls behind skips to these

// The frames as Server-Sent Events text, from the DDS thread to every HTTP client.
class FrameStream {
 public:
  void Push(std::string event) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back({++seq_, std::move(event)});
      if (events_.size() > kKeptFrames) events_.pop_front();
    }
    cv_.notify_all();
  }
  // The events after `after` (up to `timeout` of waiting for one) appended to `*out`; returns
  // the sequence number of the last one given (`after` when none).
  std::uint64_t Next(std::uint64_t after, std::string* out, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return closed_ || seq_ > after; });
    for (const auto& [seq, text] : events_) {
      if (seq > after) {
        *out += text;
        after = seq;
      }
    }
    return after;
  }
  // The last event's number less one: a new client gets the newest frame first.
  std::uint64_t Start() {
    std::lock_guard<std::mutex> lock(mutex_);
    return seq_ > 0 ? seq_ - 1 : 0;
  }
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }
  bool closed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::uint64_t, std::string>> events_;
  std::uint64_t seq_{0};
  bool closed_{false};
};

double Seconds(const transport::RosTime& t) { return t.sec + 1e-9 * t.nanosec; }

void Append(const Eigen::Isometry3d& X, Json* out) {
  const Eigen::Quaterniond q(X.linear());
  for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.x(), q.y(),
                   q.z(), q.w()}) {
    out->push_back(v);
  }
}

// One frame of the page (web/src/frames.js LiveFrames) from the newest samples.
class FrameBuilder {
 public:
  explicit FrameBuilder(const ConfiguredRobot& robot)
      : robot_(robot),
        model_(*robot.model),
        data_(model_.MakeData()),
        q_(model_.NominalJointPositions()) {}

  // The joints by name (rt/joint_states carries the URDF's names; any order, any subset).
  void TakeJoints(const transport::Ros2JointState& joints) {
    for (std::size_t i = 0; i < joints.name.size() && i < joints.position.size(); ++i) {
      const int j = model_.JointIndex(joints.name[i]);
      if (j >= 0) q_[j] = joints.position[i];
    }
    have_joints_ = true;
  }
  void TakeStatus(const transport::ControllerStatus& status) {
    status_ = status;
    have_status_ = true;
  }
  void TakeCommand(const transport::Twist& twist) { twist_ = twist; }
  void TakeTruth(const transport::GroundTruth& truth) {
    truth_ = truth;
    have_truth_ = true;
  }
  bool have_joints() const { return have_joints_; }

  std::string Event(const transport::Ros2Odometry& odom) {
    // The torso: the estimate, or with the ground truth the simulator's.
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = (have_truth_ ? truth_.q_IB : odom.q_IB).normalized().toRotationMatrix();
    X_IB.translation() = have_truth_ ? truth_.p_IB_I : odom.p_IB_I;
    model_.UpdateKinematics(X_IB, q_, &data_);
    Json bodies = Json::array(), feet = Json::array(), contacts = Json::array();
    for (const Eigen::Isometry3d& X_IBk : data_.X_IBk) Append(X_IBk, &bodies);
    const bool skating = robot_.skate->GlidesIn(LegPhase::kStance);
    Json phases = Json::array();
    for (int leg = 0; leg < model_.num_legs(); ++leg) {
      const Eigen::Isometry3d X_IF = model_.FramePose(data_, model_.legs()[leg].foot_frame);
      Append(X_IF, &feet);
      // The status says which legs touch, not with what force: a contact without an arrow,
      // unless the ground truth gives the force.
      const bool truth = have_truth_ && leg < truth_.num_legs;
      const bool touching = truth
                                ? truth_.in_contact[leg]
                                : have_status_ && leg < status_.num_legs && status_.in_contact[leg];
      const LegPhase phase =
          have_status_ && leg < status_.num_legs ? status_.leg_phase[leg] : LegPhase::kStance;
      const double kind = !touching ? 0.0 : !skating ? 3.0 : phase == LegPhase::kPush ? 2.0 : 1.0;
      const Eigen::Vector3d f = truth ? truth_.f_Wi_I[leg] : Eigen::Vector3d::Zero();
      for (double v : {X_IF.translation().x(), X_IF.translation().y(), X_IF.translation().z(),
                       f.x(), f.y(), f.z(), kind}) {
        contacts.push_back(v);
      }
      phases.push_back(ToString(phase));
    }
    // The command is in the control frame (x: the heading): drawn in I about the torso's.
    const Eigen::Vector3d x_B = X_IB.linear().col(0);
    const Eigen::Vector3d v_cmd_I =
        Eigen::AngleAxisd(std::atan2(x_B.y(), x_B.x()), Eigen::Vector3d::UnitZ()) *
        Eigen::Vector3d(twist_.linear.x(), twist_.linear.y(), 0.0);
    const Eigen::Vector3d v_est_I = X_IB.linear() * odom.v_IB_B;
    Json velocities = Json::array();
    for (double v :
         {v_cmd_I.x(), v_cmd_I.y(), v_cmd_I.z(), v_est_I.x(), v_est_I.y(), v_est_I.z()}) {
      velocities.push_back(v);
    }
    const Json frame = {{"t", Seconds(odom.stamp)},
                        {"body_poses", std::move(bodies)},
                        {"foot_poses", std::move(feet)},
                        {"contacts", std::move(contacts)},
                        {"velocities", std::move(velocities)},
                        {"phases", std::move(phases)},
                        {"source", have_truth_ ? "ground truth" : "estimate"},
                        {"mode", have_status_ ? ToString(status_.mode) : "unknown"},
                        {"fault", have_status_ ? std::string(status_.fault.data()) : ""}};
    return "data: " + frame.dump() + "\n\n";
  }

 private:
  const ConfiguredRobot& robot_;
  const RobotModel& model_;
  RobotData data_;
  Eigen::VectorXd q_;
  transport::ControllerStatus status_{};
  transport::Twist twist_{};
  transport::GroundTruth truth_{};
  bool have_truth_{false};
  bool have_joints_{false};
  bool have_status_{false};
};

// The page's folder: the assets and data.js with the scene and no frames ("live": true).
void WritePage(const LiveOptions& o, const RobotConfig& config, const ConfiguredRobot& robot,
               const fs::path& out, double rate_hz) {
  CheckPageAssets(o.assets_dir);
  const sim::WorldDescription world =
      o.world_file.empty() ? sim::WorldDescription::Flat() : sim::LoadWorld(o.world_file);
  SceneExport scene = ExportRobot(robot);
  for (const std::string& what : scene.skipped) {
    std::fprintf(stderr, "skate view --live: not drawn: %s\n", what.c_str());
  }
  const Json data = {{"format", 1},
                     {"live", true},
                     {"scenario", "live"},
                     {"robot", config.name},
                     {"pass", true},
                     {"failed", Json::array()},
                     {"rate_hz", rate_hz},
                     {"bodies", std::move(scene.bodies)},
                     {"shapes", std::move(scene.shapes)},
                     {"legs", std::move(scene.legs)},
                     {"skipped", scene.skipped},
                     {"world", ExportWorld(world)}};
  WritePageFolder(o.assets_dir, out.string(), data,
                  "The live view's scene (skate view --live); the frames come on /events.");
}

}  // namespace

int RunLiveView(const LiveOptions& o) {
  RobotConfig config;
  PluginLoader loader;
  ConfiguredRobot robot;
  transport::ParticipantOptions po;
  fs::path out;
  try {
    config = LoadRobotConfig(o.robot_config);
    robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
    out = o.out_dir.empty()
              ? fs::temp_directory_path() / ("skate-live-" + std::to_string(::getpid()))
              : fs::path(o.out_dir);
    WritePage(o, config, robot, out, config.ros2.odom_hz);
    po.domain = transport::ResolveDomain(
        config.dds_domain, o.domain >= 0 ? std::optional<int>(o.domain) : std::nullopt);
    po.profile = o.profile.empty() ? config.dds_profile : o.profile;
    po.name = "skate-view-live";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate view --live: %s\n", e.what());
    return 2;
  }
  if (!config.ros2.publish) {
    std::fprintf(stderr,
                 "skate view --live: %s: <ros2 publish=\"false\">: the host publishes no rt/odom "
                 "to watch\n",
                 o.robot_config.c_str());
    return 2;
  }

  runtime::InstallStopSignalHandlers();
  FrameStream stream;
  httplib::Server server;
  server.set_mount_point("/", out.string());
  // Browsers ask for one; a 404 would be a console error on the page.
  server.Get("/favicon.ico",
             [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  server.Get("/events", [&stream](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    auto seq = std::make_shared<std::uint64_t>(stream.Start());
    res.set_chunked_content_provider(
        "text/event-stream", [&stream, seq](std::size_t, httplib::DataSink& sink) {
          if (stream.closed()) {
            sink.done();
            return true;
          }
          std::string text;
          *seq = stream.Next(*seq, &text, std::chrono::milliseconds(500));
          if (text.empty()) text = ": waiting for rt/odom\n\n";  // an SSE comment keeps it open
          return sink.write(text.data(), text.size());
        });
  });
  if (!server.bind_to_port("127.0.0.1", o.port)) {
    std::fprintf(stderr, "skate view --live: cannot listen on 127.0.0.1:%d (in use?)\n", o.port);
    return 3;
  }
  std::thread http([&server] { server.listen_after_bind(); });

  int exit_code = 0;
  std::uint64_t frames = 0;
  try {
    transport::Participant participant(po);
    transport::Reader<transport::Ros2Odometry> odom(participant);
    transport::Reader<transport::Ros2JointState> joints(participant);
    transport::Reader<transport::ControllerStatus> status(participant);
    transport::Reader<transport::Twist> command(participant);
    std::unique_ptr<transport::Reader<transport::GroundTruth>> truth;
    if (o.truth) truth = std::make_unique<transport::Reader<transport::GroundTruth>>(participant);
    std::printf(
        "skate view --live: %s, domain %d, profile %s%s: http://127.0.0.1:%d/index.html "
        "(Ctrl-C stops)\n",
        config.name.c_str(), participant.domain(), participant.profile().c_str(),
        o.truth ? ", ground truth" : "", o.port);
    std::fflush(stdout);
    FrameBuilder builder(robot);
    transport::Ros2Odometry o_sample;
    transport::Ros2JointState j_sample;
    transport::ControllerStatus s_sample;
    transport::Twist t_sample;
    auto g_sample = std::make_unique<transport::GroundTruth>();  // large: not on the stack
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(o.duration));
    while (runtime::StopSignal() == 0 && (o.duration <= 0.0 || Clock::now() < end)) {
      if (odom.Wait(&o_sample, std::chrono::milliseconds(100)) != transport::WaitStatus::kOk) {
        continue;
      }
      if (joints.TakeLatest(&j_sample)) builder.TakeJoints(j_sample);
      if (status.TakeLatest(&s_sample)) builder.TakeStatus(s_sample);
      if (command.TakeLatest(&t_sample)) builder.TakeCommand(t_sample);
      if (truth && truth->TakeLatest(g_sample.get())) builder.TakeTruth(*g_sample);
      if (!builder.have_joints()) continue;  // the legs would be drawn at the nominal pose
      stream.Push(builder.Event(o_sample));
      ++frames;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate view --live: %s\n", e.what());
    exit_code = 2;
  }
  stream.Close();
  server.stop();
  http.join();
  std::printf("skate view --live: %llu frames streamed\n", static_cast<unsigned long long>(frames));
  return exit_code;
}

}  // namespace skate::view
