// skate-inprocess — the simulator physics and the controller plugins in one process, stepped
// exactly as lockstep does over DDS (sensors k -> estimator -> planner -> controller -> command
// k -> N physics steps), with no DDS. For tuning, and as the baseline that the DDS benchmark
// compares against. Not a replacement for skate-sim + skate-host: regression runs over DDS.
//
// Prints one JSON line of skating metrics, measured against the simulator's ground truth, the
// plan and the estimate; "fails" lists the acceptance checks that did not pass. Steady-state
// metrics use the window after --window-start (default 2 s).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "skate/config/robot_config.h"
#include "skate/robot_setup.h"
#include "skate/sim/ground_truth_log.h"
#include "skate/sim/simulator.h"
#include "skate/sim/world_description.h"

namespace {

using namespace skate;

struct RollPitch {
  double roll, pitch, yaw;
};
RollPitch RollPitchOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

// Heading frame of an orientation: x = torso forward on the horizontal, z up.
Eigen::Matrix3d HeadingFrame(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

struct Rms {
  double sum{0.0};
  long n{0};
  void Add(double e) {
    sum += e * e;
    ++n;
  }
  double value() const { return n ? std::sqrt(sum / n) : 0.0; }
};

// Everything the acceptance checks need, accumulated over a run.
class SkatingMetrics {
 public:
  SkatingMetrics(const sim::Simulator& sim, const SkateGeometry& skate,
                 const sim::WorldDescription& world, double window_start)
      : window_start_(window_start), mass_(sim.total_mass()), dt_(sim.dt()) {
    const RobotModel& model = sim.model();
    legs_ = model.num_legs();
    for (int i = 0; i < legs_; ++i) leg_joints_.push_back(model.legs()[i].joints);
    for (int p = 0; p < static_cast<int>(skate.primitives.size()); ++p) {
      const SkatePrimitive::Kind kind = skate.primitives[p].kind;
      if (kind == SkatePrimitive::Kind::kClaw) claw_ = p;
      if (kind == SkatePrimitive::Kind::kWheel) wheel_radius_ = skate.primitives[p].radius;
      if (glide_ < 0 &&
          (kind == SkatePrimitive::Kind::kWheel || kind == SkatePrimitive::Kind::kBlade ||
           kind == SkatePrimitive::Kind::kSphere))
        glide_ = p;
    }
    if (!world.planes.empty()) ground_ = world.planes.front();
    // Front legs: the two whose nominal feet are furthest forward; left legs have +y.
    std::vector<double> x(legs_);
    for (int i = 0; i < legs_; ++i) {
      const Eigen::Vector3d p = model.FootPositionInBase(i, model.legs()[i].nominal_q);
      x[i] = p.x();
      left_.push_back(p.y() > 0.0);
    }
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    for (int i = 0; i < legs_; ++i) front_.push_back(legs_ < 2 || x[i] >= sorted[1]);
    wheel_sum_.assign(legs_, 0.0);
    base_sum_.assign(legs_, 0.0);
    front_contact_.assign(legs_, 0);
    claw_in_push_.assign(legs_, false);
    phase_.assign(legs_, LegPhase::kStance);
    const auto& gt = sim.ground_truth();
    nominal_height_ = HeightAboveGround(gt.p_IB_I);
  }

  // After every physics step, with the plan that the command came from.
  void OnPhysicsStep(const sim::GroundTruth& gt, const MotionPlan& plan) {
    const RollPitch rp = RollPitchOf(gt.q_IB);
    max_roll_pitch_ = std::max({max_roll_pitch_, std::abs(rp.roll), std::abs(rp.pitch)});
    max_height_error_ =
        std::max(max_height_error_, std::abs(HeightAboveGround(gt.p_IB_I) - nominal_height_));
    Eigen::Vector3d f_skates = Eigen::Vector3d::Zero();
    for (const auto& leg : gt.legs) f_skates += leg.f_I;
    if ((gt.f_contact_I - f_skates).norm() > 1.0) ++body_contact_steps_;

    for (int i = 0; i < legs_; ++i) {
      const auto& prims = gt.legs[i].primitives;
      const bool claw = claw_ >= 0 && prims[claw_].in_contact;
      const LegPhase phase = plan.legs[i].phase;
      if (claw && phase != LegPhase::kPush) ++claw_outside_push_steps_;
      if (claw && phase == LegPhase::kPush) claw_in_push_[i] = true;
    }
    if (gt.time < window_start_) return;
    ++window_physics_steps_;
    // Positive joint work split by the phase of the leg the joint belongs to.
    for (int i = 0; i < legs_; ++i) {
      const int phase = static_cast<int>(plan.legs[i].phase);
      for (int j : leg_joints_[i])
        work_by_phase_[phase] += std::max(gt.tau_applied[j] * gt.qd[j], 0.0) * dt_;
    }
    const Eigen::Matrix3d R_IH = HeadingFrame(gt.q_IB);
    const double v_forward = R_IH.col(0).dot(gt.v_IB_I);
    for (int i = 0; i < legs_; ++i) {
      const bool on_glide = glide_ >= 0 && gt.legs[i].primitives[glide_].in_contact;
      if (front_[i] && on_glide) ++front_contact_[i];
      if (wheel_radius_ > 0.0 && on_glide && plan.legs[i].phase == LegPhase::kStance) {
        wheel_sum_[i] += gt.wheel_qd[i] * wheel_radius_;
        base_sum_[i] += v_forward;
      }
    }
  }

  // After every control step: the estimate and plan that produced it, and the truth now.
  void OnControlStep(const sim::GroundTruth& gt, const RobotState& state, const MotionPlan& plan) {
    for (int i = 0; i < legs_; ++i) {
      const LegPhase phase = plan.legs[i].phase;
      if (phase == LegPhase::kPush && phase_[i] != LegPhase::kPush) BeginPush(i, gt);
      if (phase != LegPhase::kPush && phase_[i] == LegPhase::kPush) EndPush(i);
      phase_[i] = phase;
    }
    if (gt.time < window_start_) {
      x_start_ = gt.p_IB_I.x();
      work_start_ = gt.positive_work;
      return;
    }
    // Tracking: the plan (in C) against the estimate it is tracked with (the estimate's own
    // errors are measured against the truth below; its horizontal position drifts, unobservably).
    const Eigen::Matrix3d& R_IC = state.R_IC;
    const Eigen::Vector3d p_plan_I = R_IC * plan.p_IB_C;
    const Eigen::Vector3d n_I = state.terrain.n_I;
    track_lateral_.Add(R_IC.col(1).dot(p_plan_I - state.p_IB_I));
    track_height_.Add(n_I.dot(p_plan_I - state.p_IB_I));
    // The estimate against the truth.
    const RollPitch est = RollPitchOf(state.q_IB), truth = RollPitchOf(gt.q_IB);
    est_roll_pitch_.Add(est.roll - truth.roll);
    est_roll_pitch_.Add(est.pitch - truth.pitch);
    const Eigen::Vector3d dv_H = HeadingFrame(gt.q_IB).transpose() * (state.v_IB_I - gt.v_IB_I);
    est_v_lateral_.Add(dv_H.y());
    est_v_vertical_.Add(dv_H.z());
    max_v_lateral_ = std::max(max_v_lateral_, std::abs(gt.v_IB_I.y()));
  }

  void Print(const sim::GroundTruth& gt, const char* fault) const {
    const double window = gt.time - window_start_;
    const double travelled = gt.p_IB_I.x() - x_start_;
    const double mean_speed = window > 0.0 ? travelled / window : 0.0;
    const double cot =
        (gt.positive_work - work_start_) / (mass_ * 9.81 * std::max(travelled, 1e-6));
    double front_contact = 1.0, wheel_slip = 0.0;
    for (int i = 0; i < legs_; ++i) {
      if (front_[i] && window_physics_steps_ > 0)
        front_contact = std::min(front_contact, double(front_contact_[i]) / window_physics_steps_);
      if (std::abs(base_sum_[i]) > 1e-9)
        wheel_slip = std::max(wheel_slip, std::abs(wheel_sum_[i] / base_sum_[i] - 1.0));
    }
    const bool wheels = wheel_radius_ > 0.0;
    char slip[32] = "null";
    if (wheels) std::snprintf(slip, sizeof slip, "%.3f", wheel_slip);

    std::string fails;
    auto check = [&](bool ok, const char* name) {
      if (!ok) fails += fails.empty() ? name : std::string(",") + name;
    };
    check(!fault, "fault");
    check(mean_speed >= 0.30, "mean_speed");
    check(gt.p_IB_I.x() >= 5.0, "distance");
    check(std::abs(gt.p_IB_I.y()) <= 0.3, "lateral");
    check(max_height_error_ <= 0.08, "height");
    check(max_roll_pitch_ <= 0.25, "roll_pitch");
    check(body_contact_steps_ == 0, "body_contact");
    check(front_contact >= 0.95, "front_contact");
    check(!wheels || wheel_slip <= 0.10, "wheel_slip");
    check(claw_outside_push_steps_ == 0, "claw_outside_push");
    check(pushes_ > 0 && pushes_bitten_ >= 0.9 * pushes_, "claw_in_push");
    check(alternation_errors_ == 0, "alternation");
    check(pushes_ > 0 && leaned_pushes_ == pushes_, "lean_before_push");
    check(track_lateral_.value() <= 0.02, "track_lateral");
    check(track_height_.value() <= 0.01, "track_height");
    check(est_roll_pitch_.value() <= 0.02, "est_roll_pitch");
    check(est_v_lateral_.value() <= 0.05, "est_v_lateral");
    check(est_v_vertical_.value() <= 0.05, "est_v_vertical");
    check(cot <= 0.25, "cot");

    std::printf(
        "{\"distance\": %.3f, \"mean_speed\": %.3f, \"lateral\": %.3f, \"max_v_lateral\": %.3f, "
        "\"max_roll_pitch\": %.3f, \"max_height_error\": %.3f, \"body_contact_steps\": %ld, "
        "\"front_contact\": %.3f, \"wheel_slip\": %s, \"pushes\": %d, \"pushes_bitten\": %d, "
        "\"claw_outside_push_steps\": %ld, \"alternation_errors\": %d, \"leaned_pushes\": %d, "
        "\"min_lean\": %.3f, \"track_lateral_rms\": %.4f, \"track_height_rms\": %.4f, "
        "\"est_roll_pitch_rms\": %.4f, \"est_v_lateral_rms\": %.4f, "
        "\"est_v_vertical_rms\": %.4f, \"positive_work\": %.1f, \"work_glide\": %.1f, "
        "\"work_push\": %.1f, \"work_swing\": %.1f, \"cot\": %.3f, "
        "\"fault\": \"%s\", \"fails\": \"%s\"}\n",
        gt.p_IB_I.x(), mean_speed, gt.p_IB_I.y(), max_v_lateral_, max_roll_pitch_,
        max_height_error_, body_contact_steps_, front_contact, slip, pushes_, pushes_bitten_,
        claw_outside_push_steps_, alternation_errors_, leaned_pushes_, pushes_ ? min_lean_ : 0.0,
        track_lateral_.value(), track_height_.value(), est_roll_pitch_.value(),
        est_v_lateral_.value(), est_v_vertical_.value(), gt.positive_work - work_start_,
        work_by_phase_[0], work_by_phase_[1], work_by_phase_[2], cot, fault ? fault : "",
        fails.c_str());
  }

 private:
  double HeightAboveGround(const Eigen::Vector3d& p_I) const {
    return ground_.n_I.dot(p_I) - ground_.offset;
  }

  // The COM should sit toward the pushing leg's side of the skates' support when it starts.
  void BeginPush(int leg, const sim::GroundTruth& gt) {
    if (gt.time < window_start_) return;
    const Eigen::Vector3d l_I = HeadingFrame(gt.q_IB).col(1);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int n = 0;
    for (int i = 0; i < legs_; ++i) {
      const auto& glide = gt.legs[i].primitives[glide_];
      if (!glide.in_contact) continue;
      centre += glide.p_I;
      ++n;
    }
    if (n == 0) return;
    const double lean = (left_[leg] ? 1.0 : -1.0) * l_I.dot(gt.p_ICom_I - centre / n);
    min_lean_ = pushes_ ? std::min(min_lean_, lean) : lean;
    if (lean > 0.005) ++leaned_pushes_;
    if (last_pusher_ == leg) ++alternation_errors_;
    last_pusher_ = leg;
    ++pushes_;
    counting_push_[leg] = true;
    claw_in_push_[leg] = false;
  }
  void EndPush(int leg) {
    if (!counting_push_[leg]) return;
    counting_push_[leg] = false;
    if (claw_in_push_[leg]) ++pushes_bitten_;
  }

  double window_start_, mass_, dt_;
  std::vector<std::vector<int>> leg_joints_;
  double work_by_phase_[3] = {};  // J, by LegPhase: glide (stance), push, swing
  int legs_{0}, glide_{-1}, claw_{-1};
  double wheel_radius_{0.0};
  sim::PlaneTerrain ground_;
  double nominal_height_{0.0};
  std::vector<bool> front_, left_, claw_in_push_;
  bool counting_push_[8] = {};
  std::vector<LegPhase> phase_;
  // Whole run.
  double max_roll_pitch_{0.0}, max_height_error_{0.0};
  long body_contact_steps_{0}, claw_outside_push_steps_{0};
  // Window.
  double x_start_{0.0}, work_start_{0.0}, max_v_lateral_{0.0};
  long window_physics_steps_{0};
  std::vector<long> front_contact_;
  std::vector<double> wheel_sum_, base_sum_;
  int pushes_{0}, pushes_bitten_{0}, leaned_pushes_{0}, alternation_errors_{0}, last_pusher_{-1};
  double min_lean_{0.0};
  Rms track_lateral_, track_height_, est_roll_pitch_, est_v_lateral_, est_v_vertical_;
};

// One CSV row of --trace. The plan's torso is expressed in I like the truth.
void WriteTrace(std::FILE* f, const sim::GroundTruth& gt, const RobotState& state,
                const MotionPlan& plan, const SkateGeometry& skate) {
  const RollPitch rp = RollPitchOf(gt.q_IB), est = RollPitchOf(state.q_IB);
  const Eigen::Vector3d p_plan_I = state.R_IC * plan.p_IB_C;
  std::fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", gt.time, gt.p_IB_I.x(),
               gt.p_IB_I.y(), gt.p_IB_I.z(), gt.v_IB_I.x(), gt.v_IB_I.y(), gt.v_IB_I.z(), rp.roll,
               rp.pitch, rp.yaw);
  std::fprintf(f, ",%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", state.p_IB_I.x(),
               state.p_IB_I.y(), state.p_IB_I.z(), state.v_IB_I.x(), state.v_IB_I.y(),
               state.v_IB_I.z(), est.roll, est.pitch, est.yaw);
  std::fprintf(f, ",%.4f,%.4f,%.4f,%.2f", p_plan_I.y(), p_plan_I.z(), gt.p_ICom_I.y(),
               gt.positive_work);
  for (size_t i = 0; i < gt.legs.size(); ++i) {
    bool glide = false, claw = false;
    double wheel_v = 0.0;
    for (size_t p = 0; p < skate.primitives.size(); ++p) {
      const SkatePrimitive& prim = skate.primitives[p];
      const bool c = gt.legs[i].primitives[p].in_contact;
      if (prim.kind == SkatePrimitive::Kind::kClaw) claw = claw || c;
      if (prim.kind != SkatePrimitive::Kind::kClaw && prim.kind != SkatePrimitive::Kind::kMount)
        glide = glide || c;
      if (prim.kind == SkatePrimitive::Kind::kWheel) wheel_v = gt.wheel_qd[i] * prim.radius;
    }
    std::fprintf(f, ",%d,%d,%d,%.1f,%.3f", static_cast<int>(plan.legs[i].phase), glide, claw,
                 gt.legs[i].f_I.z(), wheel_v);
  }
  std::fprintf(f, "\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Physics and controller plugins in one process (no DDS)", "skate-inprocess"};
  std::string config_path, world_path, log_path, trace_path;
  double duration = 20.0, speed = 0.35, start = 1.0, yaw_rate = 0.0, window_start = 2.0;
  std::uint64_t seed = 1;
  bool verbose = false, ground_truth_sensors = false;
  app.add_option("config", config_path, "Robot config XML")->required();
  app.add_option("--world", world_path, "World XML (default: flat)");
  app.add_option("--duration", duration, "Simulated seconds");
  app.add_option("--speed", speed, "Commanded forward speed, m/s");
  app.add_option("--yaw-rate", yaw_rate, "Commanded yaw rate, rad/s");
  app.add_option("--start", start, "Time the skating command starts, s");
  app.add_option("--window-start", window_start, "Start of the steady-state metrics window, s");
  app.add_option("--seed", seed, "Sensor noise seed");
  app.add_option("--log", log_path, "Ground-truth CSV (every control step)");
  app.add_option("--trace", trace_path,
                 "CSV per control step: truth, estimate and plan of the torso, leg phases and "
                 "contacts");
  app.add_flag("--ground-truth-sensors", ground_truth_sensors,
               "Put the true base state in the sensor frames (for skate::GroundTruthEstimator)");
  app.add_flag("-v,--verbose", verbose, "Print a line per 0.25 s");
  CLI11_PARSE(app, argc, argv);

  try {
    const RobotConfig config = LoadRobotConfig(config_path);
    PluginLoader loader;
    ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kAll);
    const sim::WorldDescription world =
        world_path.empty() ? sim::WorldDescription::Flat() : sim::LoadWorld(world_path);
    sim::SimOptions options;
    options.physics_hz = config.physics_hz;
    options.seed = seed;
    options.sensor_ground_truth = ground_truth_sensors;
    sim::Simulator simulator(sim::SimRobotDescription::FromConfig(config, robot.skate->Geometry()),
                             world, options);
    simulator.SetInitialState(simulator.NominalStance(0.0));
    const int n = simulator.num_joints(), legs = simulator.num_legs();
    const int substeps = config.physics_steps_per_control();
    SensorFrame sensors;
    sensors.SizeFor(n);
    RobotState state;
    state.SizeFor(n, legs);
    MotionPlan plan;
    plan.SizeFor(legs);
    JointCommand command;
    command.SizeFor(n);
    robot.estimator->Activate();
    robot.planner->Activate();
    robot.controller->Activate();
    std::unique_ptr<sim::GroundTruthLog> log;
    if (!log_path.empty())
      log = std::make_unique<sim::GroundTruthLog>(log_path, simulator.model(), substeps);
    std::FILE* trace = trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w");
    if (!trace_path.empty() && !trace) throw std::runtime_error("cannot write " + trace_path);
    if (trace) {
      std::fprintf(trace,
                   "t,x,y,z,vx,vy,vz,roll,pitch,yaw,est_x,est_y,est_z,est_vx,est_vy,est_vz,"
                   "est_roll,est_pitch,est_yaw,plan_y,plan_z,com_y,work");
      for (int i = 0; i < legs; ++i)
        std::fprintf(trace, ",phase%d,glide%d,claw%d,fn%d,wheel_v%d", i, i, i, i, i);
      std::fprintf(trace, "\n");
    }
    SkatingMetrics metrics(simulator, robot.skate->Geometry(), world, window_start);

    const int steps = static_cast<int>(std::lround(duration * config.control_hz));
    const char* fault = nullptr;
    for (int k = 0; k < steps; ++k) {
      simulator.FillSensorFrame(k, &sensors);
      OperatorCommand op;
      if (sensors.time >= start) {
        op.mode = SkateMode::kSkateForward;
        op.v_forward = speed;
        op.yaw_rate = yaw_rate;
      }
      UpdateStatus s = robot.estimator->Update(sensors, plan, &state);
      if (s.ok()) s = robot.planner->Update(state, op, &plan);
      if (s.ok()) s = robot.controller->Update(state, plan, &command);
      if (!s.ok()) {
        fault = s.reason();
        command.SetDamping(2.0);
      }
      simulator.SetCommand(command);
      for (int i = 0; i < substeps; ++i) {
        simulator.Step();
        metrics.OnPhysicsStep(simulator.ground_truth(), plan);
        if (log) log->Write(simulator.ground_truth());
      }
      const auto& gt = simulator.ground_truth();
      metrics.OnControlStep(gt, state, plan);
      if (trace) WriteTrace(trace, gt, state, plan, robot.skate->Geometry());
      if (verbose && k % 100 == 0) {
        const RollPitch rp = RollPitchOf(gt.q_IB);
        std::fprintf(stderr,
                     "t %6.2f  p (%6.3f %6.3f %5.3f) v (%6.3f %6.3f %6.3f) rp (%6.3f %6.3f) "
                     "est p (%6.3f %6.3f %5.3f) v (%6.3f %6.3f)  phases %d%d%d%d %s\n",
                     gt.time, gt.p_IB_I.x(), gt.p_IB_I.y(), gt.p_IB_I.z(), gt.v_IB_I.x(),
                     gt.v_IB_I.y(), gt.v_IB_I.z(), rp.roll, rp.pitch, state.p_IB_I.x(),
                     state.p_IB_I.y(), state.p_IB_I.z(), state.v_IB_I.x(), state.v_IB_I.y(),
                     static_cast<int>(plan.legs[0].phase), static_cast<int>(plan.legs[1].phase),
                     static_cast<int>(plan.legs[2].phase), static_cast<int>(plan.legs[3].phase),
                     fault ? fault : "");
      }
      if (fault) break;
    }
    if (trace) std::fclose(trace);
    metrics.Print(simulator.ground_truth(), fault);
    return fault ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate-inprocess: %s\n", e.what());
    return 2;
  }
}
