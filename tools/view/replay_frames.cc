#include "replay_frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "float_encoding.h"
#include "skate/math/plane_fit.h"

namespace skate::view {
namespace {

namespace logs = evaluation::logs;
using evaluation::Json;
using evaluation::LogTable;

constexpr float kUndefined = std::numeric_limits<float>::quiet_NaN();

// Walks a log's rows forward to the one nearest each (increasing) time asked for.
class RowCursor {
 public:
  explicit RowCursor(const LogTable& table) : table_(table), time_(table.Column(logs::kTime)) {
    if (table.rows() == 0) throw std::runtime_error(table.file() + ": no rows");
  }
  size_t At(double t) {
    while (row_ + 1 < table_.rows() &&
           std::abs(table_.At(row_ + 1, time_) - t) <= std::abs(table_.At(row_, time_) - t)) {
      ++row_;
    }
    return row_;
  }

 private:
  const LogTable& table_;
  int time_;
  size_t row_{0};
};

void Append(const Eigen::Isometry3d& X, std::vector<float>* out) {
  const Eigen::Quaterniond q(X.linear());
  for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.x(), q.y(),
                   q.z(), q.w()}) {
    out->push_back(static_cast<float>(v));
  }
}

struct Series {
  std::string label;
  std::vector<float> values;
  bool stepped{false};
};
struct Plot {
  std::string title, unit;
  std::vector<Series> series;
};

Json ToJson(const std::vector<Plot>& plots) {
  Json out = Json::array();
  for (const Plot& p : plots) {
    Json series = Json::array();
    for (const Series& s : p.series) {
      series.push_back(
          {{"label", s.label}, {"values", Base64Float32(s.values)}, {"stepped", s.stepped}});
    }
    out.push_back({{"title", p.title}, {"unit", p.unit}, {"series", series}});
  }
  return out;
}

// The contact point drawn for a leg: the lowest point of the skate primitives that carry this
// kind of contact (the claws for a push, the rolling or gliding parts otherwise).
Eigen::Vector3d ContactPoint(const SkateGeometry& skate, double foot_x_B,
                             const Eigen::Isometry3d& X_IF, bool claw) {
  Eigen::Vector3d best = X_IF.translation();
  double lowest = std::numeric_limits<double>::infinity();
  for (const SkatePrimitive& p : skate.primitives) {
    if (!p.CarriedBy(foot_x_B) || p.kind == SkatePrimitive::Kind::kMount) continue;
    if ((p.kind == SkatePrimitive::Kind::kClaw) != claw) continue;
    const Eigen::Isometry3d X_IP = X_IF * p.X_FP;
    const double z = p.LowestZ(X_IP);
    if (z < lowest) {
      lowest = z;
      best = Eigen::Vector3d(X_IP.translation().x(), X_IP.translation().y(), z);
    }
  }
  return best;
}

}  // namespace

Json ExportFrames(const FrameSources& s) {
  const RobotModel& model = *s.robot->model;
  const SkateGeometry& skate = s.robot->skate->Geometry();
  const evaluation::RunInfo& info = *s.info;
  const LogTable& gt = s.logs->ground_truth;
  const LogTable& est = s.logs->estimate;
  const LogTable& plan = s.logs->plan;
  const LogTable& der = *s.derived;
  RowCursor gt_rows(gt), est_rows(est), plan_rows(plan), der_rows(der);

  namespace g = logs::ground_truth;
  const int c_time = gt.Column(logs::kTime), c_p = gt.Column(g::kP_IB_I), c_q = gt.Column(g::kQ_IB),
            c_v = gt.Column(g::kV_IB_I), c_work = gt.Column(g::kPositiveWork);
  std::vector<int> c_joint;
  for (const std::string& joint : info.joints) c_joint.push_back(gt.Column(g::kQ, joint));
  const int num_legs = model.num_legs();
  std::vector<int> c_contact, c_force, c_glide, c_claw, c_phase;
  for (const std::string& leg : info.legs) {
    c_contact.push_back(gt.Column(g::kContact, leg));
    c_force.push_back(gt.Column(g::kF_Wi_I, leg));
    c_glide.push_back(gt.Column(g::kGlideFn, leg));
    c_claw.push_back(gt.Column(g::kClawFn, leg));
    c_phase.push_back(der.Column(logs::derived::kPhase, leg));
  }
  const int e_v = est.Column(logs::estimate::kV_IB_I);
  const int e_p = est.Column(logs::estimate::kP_IB_I), e_q = est.Column(logs::estimate::kQ_IB),
            e_n = est.Column(logs::estimate::kN_Terrain_I);
  const int c_n = gt.Column(g::kN_Terrain_I);
  const int p_p = plan.Column(logs::plan::kP_IB_C), p_q = plan.Column(logs::plan::kQ_CB);
  std::vector<int> p_foot, p_phase;
  for (const std::string& leg : info.legs) {
    p_foot.push_back(plan.Column(logs::plan::kP_BWi_C, leg));
    p_phase.push_back(plan.Column(logs::plan::kPhase, leg));
  }
  const int p_vf = plan.Column(logs::plan::kVForward), p_vl = plan.Column(logs::plan::kVLateral);
  const int d_height = der.Column(logs::derived::kHeight),
            d_est_height = der.Column(logs::derived::kEstimatedHeight),
            d_plan_height = der.Column(logs::derived::kPlanHeight),
            d_yaw_plan = der.Column(logs::derived::kYawPlan),
            d_yaw_true = der.Column(logs::derived::kYawTrue);

  std::vector<Plot> plots = {
      {"speed", "m/s", {{"commanded", {}}, {"estimated", {}}, {"true", {}}}},
      {"torso height", "m", {{"planned", {}}, {"estimated", {}}, {"true", {}}}},
      {"roll / pitch", "rad", {{"roll", {}}, {"pitch", {}}}},
      {"yaw", "rad", {{"planned", {}}, {"measured", {}}}},
      {"leg phase: 0 glide/stance, 1 push, 2 swing; leg i + 3 i", "", {}},
      {"cost of transport so far", "", {{"COT", {}}}}};
  for (const std::string& leg : info.legs) plots[4].series.push_back({leg, {}, true});

  const double t0 = gt.At(0, c_time);
  const double t_end = gt.At(gt.rows() - 1, c_time);
  const long frames = static_cast<long>(std::floor((t_end - t0) * s.rate_hz + 1e-9)) + 1;
  std::vector<float> times, body_poses, foot_poses, contacts, velocities, plan_poses, footholds;
  RobotData data = model.MakeData();
  Eigen::VectorXd q(model.num_joints());
  double path = 0.0;
  Eigen::Vector3d last_p = gt.Vector3(0, c_p);
  std::vector<double> foot_x(num_legs);
  for (int leg = 0; leg < num_legs; ++leg) foot_x[leg] = info.leg_x[leg];
  for (long k = 0; k < frames; ++k) {
    const double t = t0 + static_cast<double>(k) / s.rate_hz;
    const size_t r = gt_rows.At(t);
    times.push_back(static_cast<float>(gt.At(r, c_time)));
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = gt.Quaternion(r, c_q).toRotationMatrix();
    X_IB.translation() = gt.Vector3(r, c_p);
    for (int j = 0; j < model.num_joints(); ++j) q[j] = gt.At(r, c_joint[j]);
    model.UpdateKinematics(X_IB, q, &data);
    for (const Eigen::Isometry3d& X_IBk : data.X_IBk) Append(X_IBk, &body_poses);
    for (int leg = 0; leg < num_legs; ++leg) {
      const Eigen::Isometry3d X_IF = model.FramePose(data, model.legs()[leg].foot_frame);
      Append(X_IF, &foot_poses);
      const bool touching = gt.At(r, c_contact[leg]) != 0.0;
      const bool claw = info.skating && gt.At(r, c_claw[leg]) > gt.At(r, c_glide[leg]);
      const float kind = !touching ? 0.0f : !info.skating ? 3.0f : claw ? 2.0f : 1.0f;
      const Eigen::Vector3d p = ContactPoint(skate, foot_x[leg], X_IF, claw);
      const Eigen::Vector3d f = gt.Vector3(r, c_force[leg]);
      for (double v : {p.x(), p.y(), p.z(), f.x(), f.y(), f.z()}) {
        contacts.push_back(static_cast<float>(v));
      }
      contacts.push_back(kind);
    }
    const size_t re = est_rows.At(t), rp = plan_rows.At(t), rd = der_rows.At(t);
    // The plan as ghosts about the true torso: the reference's offset from the estimate (both
    // in C, where the planner works) applied to the truth, so that the ghost's distance from
    // the robot is the tracking error, not the estimate's drift. The footholds (each leg's
    // planned contact point from the torso, in C) hang off the ghost.
    {
      const Eigen::Matrix3d R_IB_est = est.Quaternion(re, e_q).toRotationMatrix();
      const Eigen::Matrix3d R_EC = ControlFrameRotation(est.Vector3(re, e_n), R_IB_est);
      const Eigen::Matrix3d R_IC = ControlFrameRotation(gt.Vector3(r, c_n), X_IB.linear());
      const Eigen::Vector3d p_IB_C_est = R_EC.transpose() * est.Vector3(re, e_p);
      Eigen::Isometry3d X_IP = Eigen::Isometry3d::Identity();  // P: the planned torso
      X_IP.translation() = X_IB.translation() + R_IC * (plan.Vector3(rp, p_p) - p_IB_C_est);
      X_IP.linear() = R_IC * plan.Quaternion(rp, p_q).normalized().toRotationMatrix();
      Append(X_IP, &plan_poses);
      for (int leg = 0; leg < num_legs; ++leg) {
        const Eigen::Vector3d p = X_IP.translation() + R_IC * plan.Vector3(rp, p_foot[leg]);
        for (double v : {p.x(), p.y(), p.z(), plan.At(rp, p_phase[leg])}) {
          footholds.push_back(static_cast<float>(v));
        }
      }
    }
    // Plots.
    const Eigen::Vector3d v = gt.Vector3(r, c_v), v_est = est.Vector3(re, e_v);
    // The command is in the control frame C (x: the heading on the terrain): drawn in I about
    // the torso's true heading, level.
    const Eigen::Vector3d x_B = X_IB.linear().col(0);
    const double heading = std::atan2(x_B.y(), x_B.x());
    const Eigen::Vector3d v_cmd = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                                  Eigen::Vector3d(plan.At(rp, p_vf), plan.At(rp, p_vl), 0.0);
    for (double value : {v_cmd.x(), v_cmd.y(), v_cmd.z(), v_est.x(), v_est.y(), v_est.z()}) {
      velocities.push_back(static_cast<float>(value));
    }
    auto push = [](Series& series, double value) {
      series.values.push_back(std::isfinite(value) ? static_cast<float>(value) : kUndefined);
    };
    push(plots[0].series[0], std::hypot(plan.At(rp, p_vf), plan.At(rp, p_vl)));
    push(plots[0].series[1], std::hypot(v_est.x(), v_est.y()));
    push(plots[0].series[2], std::hypot(v.x(), v.y()));
    push(plots[1].series[0], der.At(rd, d_plan_height));
    push(plots[1].series[1], der.At(rd, d_est_height));
    push(plots[1].series[2], der.At(rd, d_height));
    const Eigen::Matrix3d& R = X_IB.linear();
    push(plots[2].series[0], std::atan2(R(2, 1), R(2, 2)));
    push(plots[2].series[1], -std::asin(std::clamp(R(2, 0), -1.0, 1.0)));
    push(plots[3].series[0], der.At(rd, d_yaw_plan));
    push(plots[3].series[1], der.At(rd, d_yaw_true));
    for (int leg = 0; leg < num_legs; ++leg) {
      push(plots[4].series[leg], der.At(rd, c_phase[leg]) + 3.0 * leg);
    }
    const Eigen::Vector3d p = X_IB.translation();
    path += std::hypot(p.x() - last_p.x(), p.y() - last_p.y());
    last_p = p;
    // Undefined until the robot has moved a little (the ratio is noise before).
    const double weight = info.total_mass * s.gravity;
    push(plots[5].series[0], path > 0.2 ? gt.At(r, c_work) / (weight * path)
                                        : std::numeric_limits<double>::quiet_NaN());
  }
  return {{"rate_hz", s.rate_hz},
          {"time", Base64Float32(times)},
          {"body_poses", Base64Float32(body_poses)},
          {"foot_poses", Base64Float32(foot_poses)},
          {"contacts", Base64Float32(contacts)},
          {"velocities", Base64Float32(velocities)},
          {"plan_poses", Base64Float32(plan_poses)},
          {"footholds", Base64Float32(footholds)},
          {"plots", ToJson(plots)}};
}

}  // namespace skate::view
