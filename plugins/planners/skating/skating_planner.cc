// skate::SkatingPlanner — the paper's skating motion planner (Sec. III-B..D): hind legs
// alternate push and swing while the front legs glide (backward skating mirrors the roles);
// quintic-spline torso motion that leans toward the pushing leg before the push and into the
// next support triangle before lift-off, constant height above the terrain; the push moves the
// claw back along the glide over the push time; the swing returns the leg to nominal on a
// quintic; speed from the operator command sets the push length; small turns by yawing the
// torso while gliding, large ones (mode stand with a yaw rate) by stepping the skates around
// (step_turn.h); asked to stand while rolling, it stops on the claws (claw_brake.h).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "claw_brake.h"
#include "skate/config/parameter_reader.h"
#include "skate/math/quintic_spline.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"
#include "skate/robot_setup.h"
#include "skating_gait.h"
#include "step_turn.h"

namespace skate::plugins::skating {

class SkatingPlanner final : public MotionPlanner {
 public:
  void Configure(const PluginContext& context) override {
    const RobotModel& model = *context.model;
    const ParameterReader& p = *context.params;
    if (model.num_legs() != 4) {
      throw ConfigError(p.file(), p.line(), p.owner(),
                        "the skating gait needs four legs (front pair, hind pair); the robot has " +
                            std::to_string(model.num_legs()));
    }
    dt_ = context.control_period;
    model_ = context.model;
    skate_ = context.skate;
    data_ = model.MakeData();
    timing_.push = p.GetDouble("push_duration", timing_.push, 0.05, 5.0, "s");
    timing_.swing = p.GetDouble("swing_duration", timing_.swing, 0.05, 5.0, "s");
    timing_.glide = p.GetDouble("glide_duration", timing_.glide, 0.0, 10.0, "s");
    timing_.startup = p.GetDouble("startup_duration", timing_.startup, 0.05, 10.0, "s");
    lean_ = p.GetDouble("lean", lean_, 0.0, 0.3, "m");
    lean_crossing_ = p.GetDouble("lean_crossing", lean_crossing_, 0.0, 5.0, "s");
    if (lean_crossing_ > 0.5 * timing_.half_cycle() || lean_crossing_ > timing_.push) {
      throw ConfigError(
          p.file(), p.line(), p.owner(),
          "lean_crossing must lie within the push and the first half of a half-cycle");
    }
    swing_height_ = p.GetDouble("swing_height", swing_height_, 0.0, 0.3, "m");
    push_extra_nominal_ = p.GetDouble("push_extra", push_extra_nominal_, 0.0, 0.5, "m");
    push_length_max_ = p.GetDouble("push_length_max", push_length_max_, 0.0, 0.6, "m");
    speed_gain_ = p.GetDouble("speed_gain", speed_gain_, 0.0, 10.0, "s");
    // The front legs push backward skating; their reach and claws differ from the hind legs',
    // so the speed loop gets its own gain (the forward one by default).
    backward_speed_gain_ = p.GetDouble("backward_speed_gain", speed_gain_, 0.0, 10.0, "s");
    max_speed_ = p.GetDouble("max_speed", 1.0, 0.0, 5.0, "m/s");
    max_yaw_rate_ = p.GetDouble("max_yaw_rate", 0.3, 0.0, 3.0, "rad/s");
    // Legs by role: front = the two with the larger x in the nominal stance.
    const std::vector<Eigen::Vector3d> nominal = NominalContactPoints(model, *context.skate);
    double lowest = 0.0;
    for (int i = 0; i < 4; ++i) {
      nominal_p_BWi_[i] = nominal[i];
      lowest = std::min(lowest, nominal_p_BWi_[i].z());
    }
    // A little below the nominal stance: the hind feet then pitch nose-down soon enough when
    // they move back for the claw to bite early in the push, yet not while gliding.
    const double crouch = p.GetDouble("crouch", 0.02, -0.2, 0.2, "m");
    height_ = p.GetDouble("height", -lowest - crouch, 0.05, 3.0, "m");
    int order[4] = {0, 1, 2, 3};
    std::sort(order, order + 4,
              [&](int a, int b) { return nominal_p_BWi_[a].x() > nominal_p_BWi_[b].x(); });
    // front = order[0..1], hind = order[2..3]; within each pair, left (larger y) first.
    auto left_first = [&](int a, int b) {
      return nominal_p_BWi_[a].y() >= nominal_p_BWi_[b].y() ? std::pair{a, b} : std::pair{b, a};
    };
    std::tie(front_[0], front_[1]) = left_first(order[0], order[1]);
    std::tie(hind_[0], hind_[1]) = left_first(order[2], order[3]);
    // The torso sits this far ahead of the skates' nominal contacts: the COM then lies inside
    // the support triangle of either three-leg stance with margin, so the lateral lean can stay
    // small.
    com_forward_ = p.GetDouble("com_forward", com_forward_, -0.2, 0.2, "m");
    for (Eigen::Vector3d& p_BWi : nominal_p_BWi_) p_BWi.x() -= com_forward_;

    // Where each push starts. "nominal": at the nominal stance (the shipped configs, tuned with
    // `crouch` so that the claw bites early). "claw": where the claw meets the ground, found from
    // the model and the skate (ClawTouchOffset); the pusher moves there while it glides just
    // before its push, so the whole stroke pushes. On robots whose skates pitch slowly with the
    // foot's travel, a push from the nominal stance bit only in its last centimetres, and at low
    // speed (a short stroke) not at all.
    // backward_push_start: the same for the front legs' pushes skating backward (a skate with
    // claws at its toes only has none to meet the ground there).
    const bool forward_from_claw =
        p.GetChoice("push_start", "nominal", {"nominal", "claw"}) == "claw";
    const bool backward_from_claw =
        p.GetChoice("backward_push_start", "nominal", {"nominal", "claw"}) == "claw";
    // The swing's height from the nominal stance's contact height (nominal, as shipped) or from
    // where the skate's rolling part is when the swing begins (measured; on robots whose skates
    // pitch far onto their claws the claw dragged for the first 50-70 ms of every swing).
    swing_from_measured_height_ =
        p.GetChoice("swing_start_height", "nominal", {"nominal", "measured"}) == "measured";
    for (double& d : push_offset_[0]) d = 0.0;
    for (double& d : push_offset_[1]) d = 0.0;
    if ((forward_from_claw || backward_from_claw) && timing_.glide < kMinPrepositionTime) {
      p.Fail(forward_from_claw ? "push_start" : "backward_push_start",
             "claw moves each pusher to its claw during the glide before its push: "
             "glide_duration must be at least " +
                 std::to_string(static_cast<int>(kMinPrepositionTime * 1e3)) + " ms");
    }
    for (int backward = 0; backward < 2; ++backward) {
      if (!(backward ? backward_from_claw : forward_from_claw)) continue;
      const char* name = backward ? "backward_push_start" : "push_start";
      // Skating forward the hind legs push back along the glide, backward the front legs
      // forward. The touch point is found at the torso height the planner keeps; the offset is
      // from the planner's stance (com_forward moves the contacts back in B).
      const double direction = backward ? 1.0 : -1.0;
      for (int leg : backward ? front_ : hind_) {
        const double d = ClawTouchOffset(model, *context.skate, leg, direction, -lowest - height_,
                                         kClawClearanceAtPushStart, kMaxPushStartTravel);
        if (!std::isfinite(d)) {
          char what[256];
          std::snprintf(what, sizeof(what),
                        "claw: the claw of leg %s does not come within %.0f mm of the ground in "
                        "%.2f m of travel %s from its nominal stance, or the leg cannot reach "
                        "that far: move the claw, or set %s to nominal",
                        model.legs()[leg].name.c_str(), kClawClearanceAtPushStart * 1e3,
                        kMaxPushStartTravel, backward ? "forward" : "backward", name);
          p.Fail(name, what);
        }
        push_offset_[backward][leg] = std::max(d + direction * com_forward_, 0.0);
      }
    }

    ConfigureBrake(context, -lowest - height_);

    front_x_ = 0.5 * (nominal_p_BWi_[front_[0]].x() + nominal_p_BWi_[front_[1]].x());
    hind_x_ = 0.5 * (nominal_p_BWi_[hind_[0]].x() + nominal_p_BWi_[hind_[1]].x());

    StepTurnTiming turn;
    turn.max_angle =
        p.GetDouble("turn_step_angle", turn.max_angle, 0.02, 2.0 * kMaxTurnReach, "rad");
    turn.rotate = p.GetDouble("turn_rotate_duration", turn.rotate, 0.1, 10.0, "s");
    turn.shift = p.GetDouble("turn_shift_duration", turn.shift, 0.1, 10.0, "s");
    turn.step = p.GetDouble("turn_step_duration", turn.step, 0.1, 10.0, "s");
    turn.height = p.GetDouble("turn_step_height", turn.height, 0.0, 0.3, "m");
    turn.shift_fraction = p.GetDouble("turn_shift_fraction", turn.shift_fraction, 0.0, 1.0);
    turn.lead = p.GetDouble("turn_step_lead", turn.lead, 0.0, 1.0);
    // A skate is carried at most this far about the torso from its nominal place: in a cycle
    // it swings from lead·angle ahead to (1 - lead)·angle behind.
    const double reach = std::max(turn.lead, 1.0 - turn.lead) * turn.max_angle;
    if (reach > kMaxTurnReach + 1e-12) {
      char what[256];
      std::snprintf(what, sizeof(what),
                    "%.3f rad with turn_step_lead %.3f carries the skates %.3f rad about the "
                    "torso from their nominal places, more than %.1f rad: a smaller angle, or a "
                    "lead nearer 0.5",
                    turn.max_angle, turn.lead, reach, kMaxTurnReach);
      p.Fail("turn_step_angle", what);
    }
    // Diagonal order, as a static walk: each step leaves a triangle the next shift can reach
    // (around the stance, LF RF RH LH, the torso swayed further at 0.6 rad a cycle: 1.42-1.68 m
    // to 90° in the 12 of 18 runs that did not fall, against 0.82-1.15 m).
    // Turning right, its mirror image (LF for RF, LH for RH): a right turn with a lead in the
    // left turn's order fell in 12 of 12 runs.
    const int step_order[4] = {front_[0], hind_[1], front_[1], hind_[0]};
    const int mirrored_order[4] = {front_[1], hind_[0], front_[0], hind_[1]};
    step_turn_.Configure(turn, nominal_p_BWi_, step_order, mirrored_order);
  }

  void Activate() override { initialized_ = false; }

  UpdateStatus Update(const RobotState& state, const OperatorCommand& command,
                      MotionPlan* plan) noexcept override {
    const Eigen::Matrix3d R_CI = state.R_IC.transpose();
    const Eigen::Vector3d n_I = state.terrain.n_I;
    const double t = state.time;
    if (!initialized_) Initialize(state, state.q_IB.toRotationMatrix());

    // The operator command, bounded.
    const bool skating =
        command.mode == SkateMode::kSkateForward || command.mode == SkateMode::kSkateBackward;
    const bool backward = command.mode == SkateMode::kSkateBackward;
    const double v_cmd = std::clamp(std::abs(command.v_forward), 0.0, max_speed_);
    const double yaw_rate = std::clamp(command.yaw_rate, -max_yaw_rate_, max_yaw_rate_);

    // The path: a line through o_ along heading ψ_d, kept under the torso (no along-track
    // error: the push, not a virtual force, propels the robot).
    const Eigen::Vector3d p_IB_I = state.p_IB_I;
    // A yaw rate while standing turns by stepping; while skating it yaws the torso.
    // A cycle's rotation is timed by the yaw rate at its start, so it starts once the commanded
    // rate has settled (unchanged since the last tick): a live operator's rate ramps up at the
    // host's bounded yaw acceleration, and a cycle started on the ramp's first 0.0025 rad/s
    // would take two minutes to rotate its 0.3 rad.
    const bool yaw_settled = yaw_rate == last_yaw_rate_;
    last_yaw_rate_ = yaw_rate;
    const bool turn_requested =
        command.mode == SkateMode::kStand && std::abs(yaw_rate) > kMinStepTurnRate;
    // Asked to move: parked or braking claws glide back to the stance first.
    if ((skating || turn_requested) && brake_.engaged()) {
      double x_rolling[2];
      BrakingContactsX(state, LegPhase::kStance, x_rolling);
      brake_.Release(t, x_rolling);
    }
    if (!step_turn_.active() && turn_requested && gait_start_ < 0.0 && brake_.idle() &&
        yaw_settled && t - lateral_start_ >= lateral_.duration()) {
      step_turn_.Start(t, yaw_rate);
    }
    double turn_rate = skating ? yaw_rate : 0.0;
    if (step_turn_.active()) {
      heading_ += step_turn_.Advance(t, turn_requested ? yaw_rate : 0.0, &turn_rate);
    } else {
      heading_ += turn_rate * dt_;
    }
    const Eigen::Vector3d h_I = HeadingOnTerrain(heading_, n_I);
    const Eigen::Vector3d l_I = n_I.cross(h_I);
    origin_I_ += h_I * h_I.dot(p_IB_I - origin_I_);
    const double v_along = h_I.dot(state.v_IB_I) * (backward ? -1.0 : 1.0);
    // Turning while gliding: a skate's yaw is the torso's and it cannot slide sideways, so the
    // torso turns about the gliding pair's contacts, crabbing sideways at -x_G·ω; the pushers'
    // skates, dragged across under the torso by the turn, are set down ahead of that drift.
    const double x_glide = backward ? hind_x_ : front_x_;
    const double v_crab = skating && !step_turn_.active() ? -x_glide * turn_rate : 0.0;
    origin_I_ += l_I * (v_crab * dt_);
    turn_rate_ = skating && !step_turn_.active() ? turn_rate : 0.0;

    // Gait schedule.
    if (!skating && gait_start_ >= 0.0 && current_.segment != GaitSegment::kSwing) {
      gait_start_ = -1.0;
      // Back to the middle.
      lateral_ = QuinticSegment(y_now_, {0.0, 0.0, 0.0}, 1.0);
      lateral_start_ = t;
    }
    if (skating && gait_start_ < 0.0 && !step_turn_.active() && brake_.idle()) {
      gait_start_ = t;
      gait_y0_ = y_now_.x;
    }
    GaitPoint g;
    if (gait_start_ >= 0.0) {
      g = LocateInGait(timing_, t - gait_start_);
    } else {
      g.segment = GaitSegment::kGlide;
      g.segment_duration = 1.0;
      g.half_cycle_index = -2;  // standing
    }
    const bool new_segment =
        g.segment != current_.segment || g.half_cycle_index != current_.half_cycle_index;
    if (new_segment) BeginSegment(g, v_cmd, v_along, backward, state);
    current_ = g;
    const double ts = t - segment_start_;
    // Standing, still rolling: brake (not while a stepping turn is asked for or moves the skates).
    const double v_heading = h_I.dot(state.v_IB_I);
    if (skating || turn_requested || std::abs(v_heading) <= brake_.params().speed) {
      brake_refused_ = false;
    }
    // Rolling the other way than the claws being put down brake (a robot set down on a slope
    // first settles forward, then rolls back): the skates glide back, then the other pair brakes.
    if (brake_.stopping() &&
        (brake_.backward() ? -v_heading : v_heading) < -brake_.params().speed) {
      double x_rolling[2];
      BrakingContactsX(state, LegPhase::kStance, x_rolling);
      brake_.Release(t, x_rolling);
    }
    // Rolling one way for kBrakeDebounce (not a robot settling on its legs, which sways
    // forward and back at first).
    const int rolling = v_heading > brake_.params().speed    ? 1
                        : v_heading < -brake_.params().speed ? -1
                                                             : 0;
    if (rolling != rolling_direction_) {
      rolling_direction_ = rolling;
      rolling_since_ = t;
    }
    if (!brake_refused_ && !skating && !turn_requested && gait_start_ < 0.0 &&
        !step_turn_.active() && brake_.idle() && rolling != 0 &&
        t - rolling_since_ >= kBrakeDebounce - 1e-9 && brake_.Available(v_heading < 0.0)) {
      brake_.Engage(t, v_heading, last_x_);
    }
    const ClawBrake::Event event = brake_.Advance(t, std::abs(v_heading));
    if (event == ClawBrake::Event::kStroke && HighestBrakingClaw(state) > kClawDownHeight) {
      // A claw that did not reach the ground (the posture of a turn, a lean) would leave the
      // robot pivoting on the other one: no stroke, the robot coasts (claw_brake.h).
      double x_rolling[2];
      BrakingContactsX(state, LegPhase::kStance, x_rolling);
      brake_.Coast(t, x_rolling);
      brake_refused_ = true;
    } else if (event != ClawBrake::Event::kNone) {
      double x_claw[2];
      BrakingContactsX(state, LegPhase::kPush, x_claw);
      for (int k = 0; k < 2; ++k) brake_.ClawAt(k, x_claw[k]);
    }

    // Torso: lateral lean on quintics, constant height along the terrain normal.
    const SplinePoint y =
        gait_start_ >= 0.0 ? GaitLateral(t - gait_start_) : lateral_.Evaluate(t - lateral_start_);
    y_now_ = y;
    Eigen::Vector3d p_ref_I = origin_I_ + y.x * l_I;
    p_ref_I += (height_ - state.terrain.Height(p_ref_I)) * n_I;
    plan->step = state.step;
    plan->p_IB_C = R_CI * p_ref_I;
    plan->v_IB_C = R_CI * (h_I * h_I.dot(state.v_IB_I) + (y.v + v_crab) * l_I);
    plan->a_IB_C = R_CI * (y.a * l_I);
    Eigen::Matrix3d R_IBd;
    R_IBd.col(0) = h_I;
    R_IBd.col(1) = l_I;
    R_IBd.col(2) = n_I;
    plan->q_CB = Eigen::Quaterniond(R_CI * R_IBd);
    plan->w_IB_C = R_CI * (turn_rate * n_I);

    // Legs: nominal glide for all, then the pushing/swinging one.
    for (int i = 0; i < 4; ++i) {
      LegReference& leg = plan->legs[i];
      leg.phase = LegPhase::kStance;
      leg.phase_progress = 0.0;
      leg.p_BWi_C = nominal_p_BWi_[i];
      leg.p_BWi_C.y() -= y.x;  // the feet stay put while the torso leans
      leg.v_BWi_C.setZero();
    }
    if (step_turn_.active()) {
      // The torso shifts sideways over its skates (they cannot slide sideways); along the glide
      // the skates roll under it.
      const Eigen::Vector2d& d = step_turn_.delta();
      plan->p_IB_C += R_CI * (d.y() * l_I);
      plan->v_IB_C += R_CI * (step_turn_.delta_velocity().y() * l_I);
      for (int i = 0; i < 4; ++i) {
        LegReference& leg = plan->legs[i];
        step_turn_.Foot(i, turn_rate, &leg.p_BWi_C, &leg.v_BWi_C);
        leg.p_BWi_C.y() -= y.x;
        if (step_turn_.stepping_leg() == i) {
          leg.phase = LegPhase::kSwing;
          leg.phase_progress = step_turn_.progress();
        }
      }
    }
    if (next_pusher_ >= 0) {
      // The next pusher glides along the push's direction to where its claw meets the ground.
      LegReference& leg = plan->legs[next_pusher_];
      const SplinePoint x = preposition_.Evaluate(ts);
      leg.p_BWi_C.x() = x.x;
      leg.v_BWi_C.x() = x.v;
    }
    for (int i = 0; i < 4; ++i) {
      LegReference& leg = plan->legs[i];
      brake_.Leg(t, i, &leg.p_BWi_C.x(), &leg.v_BWi_C.x(), &leg.phase, &leg.phase_progress);
    }
    if (active_leg_ >= 0) {
      LegReference& leg = plan->legs[active_leg_];
      leg.phase_progress = std::clamp(ts / g.segment_duration, 0.0, 1.0);
      if (g.segment == GaitSegment::kPush) {
        leg.phase = LegPhase::kPush;
        const SplinePoint x = push_.Evaluate(ts);
        leg.p_BWi_C.x() = x.x;
        leg.v_BWi_C.x() = x.v;
      } else if (g.segment == GaitSegment::kSwing) {
        leg.phase = LegPhase::kSwing;
        const SplinePoint x = swing_x_.Evaluate(ts);
        const double half = 0.5 * g.segment_duration;
        const SplinePoint z = ts < half ? swing_up_.Evaluate(ts) : swing_down_.Evaluate(ts - half);
        leg.p_BWi_C.x() = x.x;
        leg.v_BWi_C.x() = x.v;
        leg.p_BWi_C.z() = nominal_p_BWi_[active_leg_].z() + z.x;
        leg.v_BWi_C.z() = z.v;
        const SplinePoint sy = swing_y_.Evaluate(ts);
        leg.p_BWi_C.y() = sy.x - y.x;
        leg.v_BWi_C.y() = sy.v;
      }
    }
    for (int i = 0; i < 4; ++i) last_x_[i] = plan->legs[i].p_BWi_C.x();
    return UpdateStatus::Ok();
  }

 private:
  // Where leg i's swing point (the skate's rolling part's contact) is now, from B, in C.
  Eigen::Vector3d MeasuredSwingPoint(const RobotState& state, int i) {
    const Eigen::Matrix3d R_IB = state.q_IB.toRotationMatrix();
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = R_IB;  // B at the origin: positions are from B
    model_->UpdateKinematics(X_IB, state.q, &data_);
    const Eigen::Isometry3d X_IF = model_->FramePose(data_, model_->legs()[i].foot_frame);
    TerrainPlane through_b = state.terrain;
    through_b.offset = 0.0;
    const Eigen::Vector3d p_BWi_I =
        skate_->ComputeContact(X_IF, R_IB, through_b, LegPhase::kSwing).p_IWi_I;
    return state.R_IC.transpose() * p_BWi_I;
  }

  // The torso's kinematics at the estimated pose (for the braking legs' contacts below).
  void UpdateKinematicsAtEstimate(const RobotState& state) {
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = state.q_IB.toRotationMatrix();
    X_IB.translation() = state.p_IB_I;
    model_->UpdateKinematics(X_IB, state.q, &data_);
  }
  // Leg i's contact point in `phase` relative to B, in C, on the terrain under the robot: the
  // point the controller's spring-damper holds (vmc_controller.cc). Needs
  // UpdateKinematicsAtEstimate first.
  Eigen::Vector3d ContactFromTorso(const RobotState& state, int i, LegPhase phase) const {
    const Eigen::Isometry3d X_IF = model_->FramePose(data_, model_->legs()[i].foot_frame);
    const Eigen::Vector3d p_IWi_I =
        skate_->ComputeContact(X_IF, state.q_IB.toRotationMatrix(), state.terrain, phase).p_IWi_I;
    return state.R_IC.transpose() * (p_IWi_I - state.p_IB_I);
  }
  // The two braking legs' contact x in `phase` (the rolling part's, the claw's), one
  // kinematics update for both.
  void BrakingContactsX(const RobotState& state, LegPhase phase, double x[2]) {
    UpdateKinematicsAtEstimate(state);
    for (int k = 0; k < 2; ++k) x[k] = ContactFromTorso(state, brake_.leg(k), phase).x();
  }
  // How far the higher of the two braking claws is above the ground its rolling part stands on
  // (m, along the terrain normal): the estimator's test of a claw down (ekf_estimator.cc,
  // claw_detection geometry).
  double HighestBrakingClaw(const RobotState& state) {
    UpdateKinematicsAtEstimate(state);
    double highest = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d claw = ContactFromTorso(state, brake_.leg(k), LegPhase::kPush);
      const Eigen::Vector3d rolling = ContactFromTorso(state, brake_.leg(k), LegPhase::kStance);
      highest = std::max(highest, state.terrain.n_I.dot(state.R_IC * (claw - rolling)));
    }
    return highest;
  }

  static Eigen::Vector3d HeadingOnTerrain(double heading, const Eigen::Vector3d& n_I) {
    const Eigen::Vector3d h(std::cos(heading), std::sin(heading), 0.0);
    Eigen::Vector3d p = h - h.dot(n_I) * n_I;
    return p.normalized();
  }

  void Initialize(const RobotState& state, const Eigen::Matrix3d& R_IB) {
    origin_I_ = state.p_IB_I;
    heading_ = std::atan2(R_IB(1, 0), R_IB(0, 0));
    lateral_ = QuinticSegment({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1.0);
    lateral_start_ = state.time;
    y_now_ = SplinePoint{};
    current_ = GaitPoint{};
    current_.half_cycle_index = -3;
    gait_start_ = -1.0;
    last_yaw_rate_ = 0.0;
    segment_start_ = state.time;
    active_leg_ = -1;
    next_pusher_ = -1;
    step_turn_.Reset();
    brake_.Reset();
    brake_refused_ = false;
    rolling_direction_ = 0;
    rolling_since_ = state.time;
    for (int i = 0; i < 4; ++i) last_x_[i] = nominal_p_BWi_[i].x();
    initialized_ = true;
  }

  // The lateral lean, t seconds after the gait started: one quintic per half-cycle from the
  // side of its pushing leg to the side of the next, crossing the middle lean_crossing after the
  // push starts. So the torso is toward the pushing leg when its push starts, over the support
  // triangle of the other three when it lifts off, and never stops between (the smallest lateral
  // acceleration for the lean). Start-up: from where the torso was to the first pusher's side.
  SplinePoint GaitLateral(double t) const {
    const double T = timing_.half_cycle();
    const double lead = 0.5 * T - lean_crossing_;  // a transition starts this long before its push
    const double first = std::max(timing_.startup - lead, dt_);
    if (t < first)
      return QuinticSegment({gait_y0_, 0.0, 0.0}, {lean_, 0.0, 0.0}, first).Evaluate(t);
    const int k = static_cast<int>((t - first) / T);
    const double from = k % 2 == 0 ? lean_ : -lean_;  // side 0 (left, +y) pushes first
    return QuinticSegment({from, 0.0, 0.0}, {-from, 0.0, 0.0}, T).Evaluate(t - first - k * T);
  }

  // The brake (claw_brake.h): where each braking skate's claw meets the ground, for a torso
  // `lowered` below the nominal stance.
  void ConfigureBrake(const PluginContext& context, double lowered) {
    const ParameterReader& p = *context.params;
    // brake: skating forward, on the hind skates' claws; backward_brake: skating backward, on
    // the front skates'. "claws": stop on them (refused if they cannot meet the ground); "off":
    // coast to a stop; "auto" (the default): claws if they meet the ground, else coasting, said
    // once at configure (many skates have claws only where the hind legs push, at the toe).
    const std::string choice[2] = {p.GetChoice("brake", "auto", {"claws", "off", "auto"}),
                                   p.GetChoice("backward_brake", "auto", {"claws", "off", "auto"})};
    ClawBrakeParams b;
    b.speed = p.GetDouble("brake_speed", b.speed, 0.0, 5.0, "m/s");
    b.deceleration = p.GetDouble("brake_deceleration", b.deceleration, 0.05, 20.0, "m/s²");
    b.length_max = p.GetDouble("brake_length_max", push_length_max_, 0.0, 0.6, "m");
    b.preposition = p.GetDouble("brake_preposition_duration", b.preposition, 0.05, 5.0, "s");
    b.preposition_max =
        p.GetDouble("brake_preposition_duration_max", b.preposition_max, b.preposition, 10.0, "s");
    b.release = p.GetDouble("brake_release_duration", b.release, 0.05, 5.0, "s");
    b.stop_speed = p.GetDouble("brake_stop_speed", b.stop_speed, 0.0, 1.0, "m/s");
    double offset[2][4];
    double x0[4];
    for (int i = 0; i < 4; ++i) {
      x0[i] = nominal_p_BWi_[i].x();
      offset[0][i] = offset[1][i] = std::numeric_limits<double>::quiet_NaN();
    }
    for (int backward = 0; backward < 2; ++backward) {
      if (choice[backward] == "off") continue;
      const char* name = backward ? "backward_brake" : "brake";
      const double direction = backward ? 1.0 : -1.0;
      for (int leg : backward ? front_ : hind_) {
        // Down to the ground (no clearance): on the shipped skates the claw barely gets lower
        // with more travel (a skate pitched further lifts it again), so this is where it bites.
        const double d = ClawTouchOffset(*context.model, *context.skate, leg, direction, lowered,
                                         0.0, kMaxPushStartTravel);
        if (!std::isfinite(d)) {
          char what[320];
          std::snprintf(what, sizeof(what),
                        "claws: the claw of leg %s does not meet the ground within %.2f m of "
                        "travel %s from its nominal stance, or the leg cannot reach that far, so "
                        "skating %s the robot cannot brake on its claws",
                        context.model->legs()[leg].name.c_str(), kMaxPushStartTravel,
                        backward ? "forward" : "backward", backward ? "backward" : "forward");
          if (choice[backward] == "claws") {
            p.Fail(name, std::string(what) + ": move the claw, or set " + name +
                             " to off (coast to a stop)");
          }
          std::fprintf(stderr,
                       "%s:%d: skating planner: %s %s; it coasts to a stop (set %s to "
                       "off to say so)\n",
                       p.file().c_str(), p.line(), name, what, name);
          // Both legs of the pair brake or neither (Available).
          break;
        }
        offset[backward][leg] = std::max(d + direction * com_forward_, 0.0);
      }
    }
    brake_.Configure(b, x0, hind_, front_, offset);
  }

  // Plans the leg splines of a segment that starts now.
  void BeginSegment(const GaitPoint& g, double v_cmd, double v_along, bool backward,
                    const RobotState& state) {
    segment_start_ = state.time;
    const int* pushers = backward ? front_ : hind_;
    active_leg_ = -1;
    // The contact moves against the travel; in the torso frame a planted claw moves back at the
    // torso's speed, so the push starts and ends at that speed (no braking when the claw bites)
    // and adds `extra` on top, set by the speed error.
    const double direction = backward ? 1.0 : -1.0;
    const double v_rel = std::clamp(v_along, 0.0, max_speed_);
    next_pusher_ = -1;
    if (g.half_cycle_index >= -1 &&
        (g.segment == GaitSegment::kStartup || g.segment == GaitSegment::kGlide)) {
      // The leg that pushes next: the first pusher at start-up, else the other side.
      const int leg = pushers[g.segment == GaitSegment::kStartup ? 0 : 1 - g.pushing_side];
      const double offset = push_offset_[backward][leg];
      if (offset > 0.0) {
        next_pusher_ = leg;
        const double x0 = nominal_p_BWi_[leg].x();
        preposition_ =
            QuinticSegment({x0, 0.0, 0.0}, {x0 + direction * offset, 0.0, 0.0}, g.segment_duration);
      }
    }
    switch (g.segment) {
      case GaitSegment::kPush: {
        active_leg_ = pushers[g.pushing_side];
        const double extra =
            v_cmd > 0.0
                ? std::max(push_extra_nominal_ +
                               (backward ? backward_speed_gain_ : speed_gain_) * (v_cmd - v_along),
                           0.0)
                : 0.0;
        const double length =
            std::min(v_rel * g.segment_duration + extra, push_length_max_) * (v_cmd > 0.0);
        const double v_push = v_cmd > 0.0 ? std::min(v_rel, length / g.segment_duration) : 0.0;
        const double x0 =
            nominal_p_BWi_[active_leg_].x() + direction * push_offset_[backward][active_leg_];
        push_ =
            QuinticSegment({x0, direction * v_push, 0.0},
                           {x0 + direction * length, direction * v_push, 0.0}, g.segment_duration);
        push_end_ = push_.Evaluate(g.segment_duration);
        break;
      }
      case GaitSegment::kSwing: {
        active_leg_ = pushers[g.pushing_side];
        swing_x_ = QuinticSegment(push_end_, {nominal_p_BWi_[active_leg_].x(), 0.0, 0.0},
                                  g.segment_duration);
        // swing_start_height measured: the swing lifts from where the skate's rolling part is,
        // not from the ground: after a push it is up by the skate's pitch onto its claw, and a
        // swing from the ground drove the claw on into it.
        // (At most the apex: a skate already that high rises no further before it comes down.)
        const double swing_z0 = swing_from_measured_height_
                                    ? std::min(MeasuredSwingPoint(state, active_leg_).z() -
                                                   nominal_p_BWi_[active_leg_].z(),
                                               swing_height_)
                                    : 0.0;
        {
          // The turn drags a stance skate sideways in B at -(x_P - x_G)·ω; over its stance
          // (two half-cycles less the swing) it should pass through nominal halfway.
          const double x_g = backward ? hind_x_ : front_x_;
          const double drift = -(nominal_p_BWi_[active_leg_].x() - x_g) * turn_rate_;
          const double half_drift = 0.5 * drift * (2.0 * timing_.half_cycle() - g.segment_duration);
          const double y0 = nominal_p_BWi_[active_leg_].y();
          swing_y_ = QuinticSegment({y0 + half_drift, 0.0, 0.0}, {y0 - half_drift, 0.0, 0.0},
                                    g.segment_duration);
        }
        const double half = 0.5 * g.segment_duration;
        swing_up_ = QuinticSegment({swing_z0, 0.0, 0.0}, {swing_height_, 0.0, 0.0}, half);
        swing_down_ = QuinticSegment({swing_height_, 0.0, 0.0}, {0.0, 0.0, 0.0}, half);
        break;
      }
      case GaitSegment::kStartup:
      case GaitSegment::kGlide:
        break;
    }
  }

  static constexpr double kMinStepTurnRate = 1e-3;  // rad/s
  // rad: how far a stepping turn may carry a skate about the torso from its nominal place (the
  // planner's bound on a cycle's angle before the lead; wheels_step_turn swings 0.55 either
  // side).
  static constexpr double kMaxTurnReach = 0.6;
  // m: a claw this close to the ground its rolling part stands on is down when the stroke
  // starts (the estimator's claw_contact_height is 0.2 mm; the stroke presses it on from here).
  // In a turn's posture a claw 2.2-5.3 mm up never bit, and the robot pivoted on the other.
  static constexpr double kClawDownHeight = 0.002;
  static constexpr double kBrakeDebounce = 0.1;  // s
  // push_start claw: the pusher stops this far above the ground (m) and has at least this long
  // (s) to get there.
  static constexpr double kClawClearanceAtPushStart = 0.003;
  static constexpr double kMinPrepositionTime = 0.05;
  static constexpr double kMaxPushStartTravel = 0.3;  // m: where a claw must meet the ground by

  GaitTiming timing_;
  StepTurn step_turn_;
  ClawBrake brake_;
  bool brake_refused_{false};
  int rolling_direction_{0};  // sign of the torso's speed along the heading beyond brake_speed
  double rolling_since_{
      0.0};  // s, since when  // a claw missed the ground: coasting until still or asked to move
  double last_x_[4] = {};  // m, each leg's reference x in the previous tick's plan
  double dt_{0.0025};
  double lean_{0.03}, lean_crossing_{0.3}, swing_height_{0.06}, com_forward_{0.0};
  double push_extra_nominal_{0.0}, push_length_max_{0.16}, speed_gain_{0.3};
  double backward_speed_gain_{0.3};
  double max_speed_{1.0}, max_yaw_rate_{0.3};
  double height_{0.5};
  Eigen::Vector3d nominal_p_BWi_[4];
  int front_[2] = {0, 1};
  int hind_[2] = {2, 3};
  bool initialized_{false};
  Eigen::Vector3d origin_I_{Eigen::Vector3d::Zero()};
  double heading_{0.0};
  double gait_start_{-1.0};
  double segment_start_{0.0};
  double lateral_start_{0.0};
  double last_yaw_rate_{0.0};  // rad/s, the command of the previous tick
  double gait_y0_{0.0};
  SplinePoint y_now_;
  GaitPoint current_;
  int active_leg_{-1};
  int next_pusher_{-1};  // gliding to its push start this segment, or -1
  // m along the push from the nominal contact to the push start, [forward, backward][leg]
  double push_offset_[2][4] = {};
  bool swing_from_measured_height_{false};
  const RobotModel* model_{nullptr};
  const SkateModel* skate_{nullptr};
  RobotData data_;
  QuinticSegment preposition_;
  QuinticSegment lateral_, push_, swing_x_, swing_y_, swing_up_, swing_down_;
  double front_x_{0.0}, hind_x_{0.0};  // mean x of each pair's nominal contacts in B, m
  double turn_rate_{0.0};              // yaw rate of the gliding turn this tick, rad/s
  SplinePoint push_end_;
};

}  // namespace skate::plugins::skating

SKATE_PLUGIN_LIBRARY("skate_skating_planner",
                     SKATE_PLUGIN_CLASS(skate::plugins::skating::SkatingPlanner,
                                        "skate::SkatingPlanner"))
