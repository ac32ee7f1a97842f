#include "run_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "csv_table.h"
#include "skate/math/plane_fit.h"

namespace skate::tools {
namespace {

struct Rms {
  double sum{0.0};
  long n{0};
  void Add(double e) {
    sum += e * e;
    ++n;
  }
  double value() const { return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0; }
};

Eigen::Quaterniond Quat(const CsvTable& t, size_t r, int w) {
  return Eigen::Quaterniond(t.At(r, w), t.At(r, w + 1), t.At(r, w + 2), t.At(r, w + 3))
      .normalized();
}

void RollPitch(const Eigen::Matrix3d& R, double* roll, double* pitch) {
  *roll = std::atan2(R(2, 1), R(2, 2));
  *pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
}

constexpr double kPi = 3.14159265358979323846;

double Heading(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// Signed distance of `p` to the convex hull of `points` (positive inside), for 3 or more points.
double SupportMargin(std::vector<Eigen::Vector2d> points, const Eigen::Vector2d& p) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain, counter-clockwise
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 0 ? k - 1 : 0);
  if (hull.size() < 3) return -1e9;
  double margin = 1e9;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d d = hull[(i + 1) % hull.size()] - a;
    margin = std::min(margin, (d.x() * (p - a).y() - d.y() * (p - a).x()) / d.norm());
  }
  return margin;
}

// A few numbers from a flat JSON object written by skate-host / skate-sim.
double JsonNumber(const std::string& file, const std::string& key, double fallback) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return fallback;
  return std::strtod(text.c_str() + at + key.size() + 3, nullptr);
}

}  // namespace

RunMetrics ComputeRunMetrics(const RunInfo& info) {
  const CsvTable gt = CsvTable::Load(info.report_dir + "/ground_truth.csv");
  const CsvTable est = CsvTable::Load(info.report_dir + "/estimate.csv");
  const CsvTable plan = CsvTable::Load(info.report_dir + "/plan.csv");
  RunMetrics m;
  auto& v = m.values;
  const size_t n = gt.rows();
  if (n < 2) throw std::runtime_error(gt.file() + ": fewer than two rows");
  const int substeps = static_cast<int>(std::lround(info.physics_hz / info.control_hz));
  const int c_t = gt.Column("time"), c_x = gt.Column("p_IB_x"), c_y = gt.Column("p_IB_y"),
            c_z = gt.Column("p_IB_z"), c_q = gt.Column("q_IB_w"), c_vx = gt.Column("v_IB_x"),
            c_fc = gt.Column("f_contact_x"), c_work = gt.Column("positive_work"),
            c_comx = gt.Column("com_x");
  const int legs = static_cast<int>(info.legs.size());

  // Falls, from the truth at the physics rate: height above and attitude against the terrain
  // under the base (the simulator's probe), so a ramp or a bump is not a fall.
  const int c_tz = gt.Column("terrain_z"), c_tn = gt.Column("terrain_nx");
  auto terrain_z = [&](size_t r) {
    const double z = gt.At(r, c_tz);
    return std::isfinite(z) ? z : 0.0;
  };
  const double z0 = gt.At(0, c_z) - terrain_z(0);
  double max_height_dev = 0, max_roll_pitch = 0, max_other_contact = 0;
  for (size_t r = 0; r < n; ++r) {
    const Eigen::Matrix3d R = Quat(gt, r, c_q).toRotationMatrix();
    const Eigen::Vector3d n_t(gt.At(r, c_tn), gt.At(r, c_tn + 1), gt.At(r, c_tn + 2));
    const Eigen::Matrix3d R_IT = ControlFrameRotation(n_t, R);
    double roll, pitch;
    RollPitch(R_IT.transpose() * R, &roll, &pitch);
    max_roll_pitch = std::max({max_roll_pitch, std::abs(roll), std::abs(pitch)});
    max_height_dev = std::max(max_height_dev, std::abs(gt.At(r, c_z) - terrain_z(r) - z0));
    Eigen::Vector3d other(gt.At(r, c_fc), gt.At(r, c_fc + 1), gt.At(r, c_fc + 2));
    for (const std::string& leg : info.legs) {
      const int c = gt.Column(leg + "_f_x");
      other -= Eigen::Vector3d(gt.At(r, c), gt.At(r, c + 1), gt.At(r, c + 2));
    }
    max_other_contact = std::max(max_other_contact, other.norm());
  }
  v["height_deviation"] = max_height_dev;
  v["roll_pitch"] = max_roll_pitch;
  v["non_skate_contact_force"] = max_other_contact;
  if (max_height_dev > 0.08) m.fell_reason = "base height left ±0.08 m of nominal";
  if (max_roll_pitch > 0.25) m.fell_reason = "|roll| or |pitch| above 0.25 rad";
  if (max_other_contact > 5.0) m.fell_reason = "something other than a skate touched the ground";
  m.fell = !m.fell_reason.empty();

  // Distance, speed, drift, COT over the window.
  size_t w0 = 0;
  while (w0 + 1 < n && gt.At(w0, c_t) < info.window_start) ++w0;
  const double heading0 = Heading(Quat(gt, 0, c_q).toRotationMatrix());
  const Eigen::Vector2d h(std::cos(heading0), std::sin(heading0)), l(-h.y(), h.x());
  auto xy = [&](size_t r) { return Eigen::Vector2d(gt.At(r, c_x), gt.At(r, c_y)); };
  double path = 0, path_window = 0;
  for (size_t r = 1; r < n; ++r) {
    const double d = (xy(r) - xy(r - 1)).norm();
    path += d;
    if (r > w0) path_window += d;
  }
  const double t_window = gt.At(n - 1, c_t) - gt.At(w0, c_t);
  // Skating backward (any tick in mode skate_backward): distances count backward, and the hind
  // legs are the gliding pair.
  bool backward = false;
  {
    const int p_mode = plan.Column("mode");
    for (size_t k = 0; k < plan.rows() && !backward; ++k) backward = plan.At(k, p_mode) == 2.0;
  }
  v["distance"] = path;
  v["straight_distance"] = (backward ? -1.0 : 1.0) * h.dot(xy(n - 1) - xy(0));
  v["mean_speed"] = t_window > 0 ? path_window / t_window : 0.0;
  v["lateral_drift"] = std::abs(l.dot(xy(n - 1) - xy(0)));
  const double work = gt.At(n - 1, c_work) - gt.At(w0, c_work);
  v["positive_work"] = work;
  v["mean_positive_power"] = t_window > 0 ? work / t_window : 0.0;
  // Eq. 5 with v_avg = net displacement over the window / its duration: a static walk's sway
  // (or a skater's lean) lengthens the path but carries nobody anywhere.
  const double net_window = (xy(n - 1) - xy(w0)).norm();
  v["average_speed"] = t_window > 0 ? net_window / t_window : 0.0;
  v["cot"] = net_window > 0 ? work / (info.total_mass * 9.81 * net_window) : 1e9;
  v["cot_along_path"] = path_window > 0 ? work / (info.total_mass * 9.81 * path_window) : 1e9;
  // The same from what the host itself knows: its sensor frames' drive torques and joint rates
  // (control rate) and its estimator's displacement, over the same window.
  {
    const CsvTable sensors = CsvTable::Load(info.report_dir + "/sensors.csv");
    const int s_t = sensors.Column("time");
    std::vector<int> qd_col, tau_col;
    for (const std::string& j : info.joints) {
      qd_col.push_back(sensors.Column("qd_" + j));
      tau_col.push_back(sensors.Column("tau_" + j));
    }
    const double dt = 1.0 / info.control_hz;
    double work_host = 0.0;
    for (size_t k = 0; k < sensors.rows(); ++k) {
      if (sensors.At(k, s_t) < info.window_start) continue;
      for (size_t j = 0; j < qd_col.size(); ++j) {
        work_host += std::max(sensors.At(k, tau_col[j]) * sensors.At(k, qd_col[j]), 0.0) * dt;
      }
    }
    const int e_t = est.Column("time"), e_px = est.Column("x");
    size_t e0 = 0;
    while (e0 + 1 < est.rows() && est.At(e0, e_t) < info.window_start) ++e0;
    const size_t e1 = est.rows() - 1;
    const double d_est = std::hypot(est.At(e1, e_px) - est.At(e0, e_px),
                                    est.At(e1, e_px + 1) - est.At(e0, e_px + 1));
    const double t_est = est.At(e1, e_t) - est.At(e0, e_t);
    v["positive_work_estimated"] = work_host;
    v["mean_positive_power_estimated"] = t_est > 0 ? work_host / t_est : 0.0;
    v["cot_estimated"] = d_est > 0 ? work_host / (info.total_mass * 9.81 * d_est) : 1e9;
  }
  // The heading, unwrapped (turns may exceed π).
  std::vector<double> heading(n);
  heading[0] = heading0;
  for (size_t r = 1; r < n; ++r) {
    const double d = Heading(Quat(gt, r, c_q).toRotationMatrix()) - heading[r - 1];
    heading[r] = heading[r - 1] + std::remainder(d, 2.0 * kPi);
  }
  v["final_heading_change"] = heading[n - 1] - heading0;
  // The stepping turn: from the first tick standing with a yaw rate to the end of the run.
  {
    const int p_mode = plan.Column("mode"), p_rate = plan.Column("yaw_rate");
    v["step_turn_heading_change"] = 0.0;
    for (size_t k = 0; k < plan.rows(); ++k) {
      if (plan.At(k, p_mode) == 0.0 && std::abs(plan.At(k, p_rate)) > 1e-3) {
        const size_t r = std::min(n - 1, k * static_cast<size_t>(substeps));
        v["step_turn_heading_change"] = std::abs(heading[n - 1] - heading[r]);
        break;
      }
    }
  }

  // Skating: wheels, claws, COM shift before pushes.
  std::vector<int> phase_col(legs), glide_col(legs), claw_col(legs), wheel_col(legs);
  for (int i = 0; i < legs; ++i) {
    phase_col[i] = plan.Column("phase_" + info.legs[i]);
    glide_col[i] = gt.Column(info.legs[i] + "_glide_fn");
    claw_col[i] = gt.Column(info.legs[i] + "_claw_fn");
    wheel_col[i] = gt.Column(info.legs[i] + "_wheel_qd");
  }
  auto phase_at = [&](size_t gt_row, int leg) {
    const size_t k = std::min(plan.rows() - 1, gt_row / static_cast<size_t>(substeps));
    return static_cast<int>(plan.At(k, phase_col[leg]));
  };
  if (info.skating) {
    long front_steps = 0, front_contact = 0, claw_outside = 0, steps = 0;
    // Rolling without slip: each gliding wheel's rim speed against the base's forward speed
    // (heading frame, signed), summed over the steps that wheel glides on the ground.
    std::vector<double> wheel_sum(legs, 0.0), base_sum(legs, 0.0);
    for (size_t r = w0; r < n; ++r) {
      ++steps;
      const double yaw = Heading(Quat(gt, r, c_q).toRotationMatrix());
      const double v_forward = std::cos(yaw) * gt.At(r, c_vx) + std::sin(yaw) * gt.At(r, c_vx + 1);
      for (int i = 0; i < legs; ++i) {
        const int phase = phase_at(r, i);
        const bool gliding = gt.At(r, glide_col[i]) > 1.0;
        if ((info.leg_x[i] > 0) != backward) {  // the gliding pair
          ++front_steps;
          if (gliding) ++front_contact;
        }
        if (phase != 1 && gt.At(r, claw_col[i]) > 5.0) ++claw_outside;
        // The gliding pair only: their feet stay put under the torso, so the torso's speed is
        // their wheels' ground speed; a pusher's foot still moves in the torso frame after its
        // swing (set down, then pulled to its nominal place).
        if (info.wheel_radius > 0 && phase == 0 && gliding && (info.leg_x[i] > 0) != backward) {
          wheel_sum[i] += gt.At(r, wheel_col[i]) * info.wheel_radius;
          base_sum[i] += v_forward;
        }
      }
    }
    double wheel_error = 0.0;
    for (int i = 0; i < legs; ++i) {
      if (std::abs(base_sum[i]) > 1e-9) {
        wheel_error = std::max(wheel_error, std::abs(wheel_sum[i] / base_sum[i] - 1.0));
      }
    }
    v["front_wheel_contact"] = front_steps ? static_cast<double>(front_contact) / front_steps : 0;
    v["claw_contact_outside_push"] = steps ? static_cast<double>(claw_outside) / (steps * legs) : 0;
    if (info.wheel_radius > 0) v["wheel_speed_error"] = wheel_error;
    // Pushes: which leg, did its claw bite, and where was the COM when it began.
    int pushes = 0, bitten = 0, alternations = 0, successions = 0, last_leg = -1;
    double min_shift = 1e9, last_com_lateral = 0;
    bool have_last = false;
    std::vector<int> previous(legs, 0);
    for (size_t r = 0; r < n; ++r) {
      for (int i = 0; i < legs; ++i) {
        const int phase = phase_at(r, i);
        if (phase == 1 && previous[i] != 1) {  // a push begins
          ++pushes;
          if (last_leg >= 0) ++successions;
          if (last_leg >= 0 && last_leg != i) ++alternations;
          const double com_lateral = l.dot(Eigen::Vector2d(gt.At(r, c_comx), gt.At(r, c_comx + 1)));
          if (have_last && last_leg != i) {
            const double side = info.leg_y[i] > 0 ? 1.0 : -1.0;
            min_shift = std::min(min_shift, side * 0.5 * (com_lateral - last_com_lateral));
          }
          last_com_lateral = com_lateral;
          have_last = true;
          last_leg = i;
          // Did the claw carry load during this push?
          double max_claw = 0;
          for (size_t s = r; s < n && phase_at(s, i) == 1; ++s)
            max_claw = std::max(max_claw, gt.At(s, claw_col[i]));
          if (max_claw > 20.0) ++bitten;
        }
        previous[i] = phase;
      }
    }
    v["pushes"] = pushes;
    v["claw_bite_fraction"] = pushes ? static_cast<double>(bitten) / pushes : 0;
    v["push_alternation"] = successions > 0 ? static_cast<double>(alternations) / successions : 0;
    v["com_shift_before_push"] = pushes > 1 ? min_shift : 0;
  }

  // Tracking (plan vs the estimate it was computed for) and estimator error (vs truth).
  const int e_x = est.Column("x"), e_q = est.Column("qw"), e_v = est.Column("vx"),
            e_n = est.Column("terrain_nx");
  const int p_x = plan.Column("x_ref_C"), p_q = plan.Column("qw_ref_CB");
  Rms lateral, height, roll_err, pitch_err, vlat_err, vvert_err, yaw_err;
  for (size_t k = 1; k < est.rows() && k < plan.rows(); ++k) {
    const double t = est.At(k, 1);
    const size_t r = std::min(n - 1, k * static_cast<size_t>(substeps) - 1);
    const Eigen::Matrix3d R_est = Quat(est, k, e_q).toRotationMatrix();
    const Eigen::Vector3d n_est(est.At(k, e_n), est.At(k, e_n + 1), est.At(k, e_n + 2));
    const Eigen::Matrix3d R_IC = ControlFrameRotation(n_est, R_est);
    const Eigen::Vector3d p_C =
        R_IC.transpose() * Eigen::Vector3d(est.At(k, e_x), est.At(k, e_x + 1), est.At(k, e_x + 2));
    const Eigen::Matrix3d R_true = Quat(gt, r, c_q).toRotationMatrix();
    if (t < info.window_start) continue;
    lateral.Add(plan.At(k, p_x + 1) - p_C.y());
    height.Add(plan.At(k, p_x + 2) - p_C.z());
    // Heading: the plan's (in C, which the estimate places) against the true one.
    const Eigen::Quaterniond q_CBd(plan.At(k, p_q), plan.At(k, p_q + 1), plan.At(k, p_q + 2),
                                   plan.At(k, p_q + 3));
    const double yaw_d = Heading(R_IC * q_CBd.normalized().toRotationMatrix());
    yaw_err.Add(std::remainder(yaw_d - Heading(R_true), 2.0 * kPi));
    double re, pe, rt, pt;
    RollPitch(R_est, &re, &pe);
    RollPitch(R_true, &rt, &pt);
    roll_err.Add(re - rt);
    pitch_err.Add(pe - pt);
    // Velocities in the true heading frame.
    const double yaw = Heading(R_true);
    const Eigen::Matrix3d R_IH =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d v_true(gt.At(r, c_vx), gt.At(r, c_vx + 1), gt.At(r, c_vx + 2));
    const Eigen::Vector3d v_est(est.At(k, e_v), est.At(k, e_v + 1), est.At(k, e_v + 2));
    const Eigen::Vector3d dv = R_IH.transpose() * (v_est - v_true);
    vlat_err.Add(dv.y());
    vvert_err.Add(dv.z());
  }
  v["lateral_tracking_rms"] = lateral.value();
  v["height_tracking_rms"] = height.value();
  v["yaw_tracking_rms"] = yaw_err.value();
  v["estimator_roll_pitch_rms"] = std::max(roll_err.value(), pitch_err.value());
  v["estimator_lateral_velocity_rms"] = vlat_err.value();
  v["estimator_vertical_velocity_rms"] = vvert_err.value();

  // Walking: the commanded speed held, and the COM over the support polygon whenever three or
  // more feet carry load. Plus derived.csv at the control rate (for the regression plots): the
  // torso and COM in the initial heading frame, the plan and estimate beside them, every leg's
  // phase, contact point relative to the torso (heading frame) and normal force.
  {
    const int p_vf = plan.Column("v_forward");
    double v_cmd_sum = 0;
    long v_cmd_n = 0;
    for (size_t k = 0; k < plan.rows(); ++k) {
      if (plan.At(k, 1) < info.window_start) continue;
      v_cmd_sum += plan.At(k, p_vf);
      ++v_cmd_n;
    }
    const double v_cmd = v_cmd_n ? v_cmd_sum / static_cast<double>(v_cmd_n) : 0.0;
    v["commanded_speed"] = v_cmd;
    v["speed_error"] = std::abs(v_cmd) > 1e-6
                           ? std::abs(v["average_speed"] - std::abs(v_cmd)) / std::abs(v_cmd)
                           : 0;
    std::vector<int> q_col, fz_col(legs);
    for (const std::string& j : info.joints) q_col.push_back(gt.Column("q_" + j));
    for (int i = 0; i < legs; ++i) fz_col[i] = gt.Column(info.legs[i] + "_f_z");
    std::FILE* out = std::fopen((info.report_dir + "/derived.csv").c_str(), "w");
    if (out) {
      std::fprintf(out,
                   "time,along,lateral,height,com_along,com_lateral,com_height,est_lateral,"
                   "est_height,plan_lateral,plan_height,support_margin");
      for (const std::string& leg : info.legs) {
        std::fprintf(out, ",phase_%s,foot_x_%s,foot_y_%s,fz_%s", leg.c_str(), leg.c_str(),
                     leg.c_str(), leg.c_str());
      }
      std::fprintf(out, ",yaw_plan,yaw_true\n");
    }
    Eigen::VectorXd q(static_cast<Eigen::Index>(q_col.size()));
    std::vector<Eigen::Vector3d> feet;
    double min_margin = 1e9;
    long supported_rows = 0;
    const Eigen::Vector2d origin = xy(0);
    for (size_t k = 1; k < est.rows() && k < plan.rows(); ++k) {
      const size_t r = std::min(n - 1, k * static_cast<size_t>(substeps) - 1);
      const double t = gt.At(r, c_t);
      const Eigen::Matrix3d R = Quat(gt, r, c_q).toRotationMatrix();
      const Eigen::Vector2d com(gt.At(r, c_comx), gt.At(r, c_comx + 1));
      double margin = std::nan("");
      feet.clear();
      if (info.contact_points) {
        Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
        X_IB.linear() = R;
        X_IB.translation() = Eigen::Vector3d(gt.At(r, c_x), gt.At(r, c_y), gt.At(r, c_z));
        for (size_t j = 0; j < q_col.size(); ++j)
          q[static_cast<Eigen::Index>(j)] = gt.At(r, q_col[j]);
        info.contact_points(X_IB, q, &feet);
        // The support triangle while a leg swings: legs the plan has in stance whose feet touch
        // (> 1 N); a swing foot still loaded at lift-off or already at touch-down does not
        // count. (With all feet down the margin is logged, not judged: a shift between two
        // triangles crosses a diagonal.)
        std::vector<Eigen::Vector2d> loaded;
        int swinging = 0;
        for (int i = 0; i < legs && i < static_cast<int>(feet.size()); ++i) {
          if (phase_at(r, i) == 2) ++swinging;
          if (phase_at(r, i) != 2 && gt.At(r, fz_col[i]) > 1.0)
            loaded.emplace_back(feet[i].x(), feet[i].y());
        }
        if (loaded.size() >= 3) margin = SupportMargin(loaded, com);
        if (loaded.size() >= 3 && swinging > 0) {
          if (t >= info.window_start) {
            min_margin = std::min(min_margin, margin);
            ++supported_rows;
          }
        }
      }
      if (!out) continue;
      const Eigen::Matrix3d R_est = Quat(est, k, e_q).toRotationMatrix();
      const Eigen::Vector3d n_est(est.At(k, e_n), est.At(k, e_n + 1), est.At(k, e_n + 2));
      const Eigen::Matrix3d R_IC = ControlFrameRotation(n_est, R_est);
      const Eigen::Vector3d plan_I =
          R_IC * Eigen::Vector3d(plan.At(k, p_x), plan.At(k, p_x + 1), plan.At(k, p_x + 2));
      const Eigen::Vector2d base = xy(r) - origin;
      const Eigen::Vector2d com_rel = com - origin;
      const Eigen::Vector2d est_rel = Eigen::Vector2d(est.At(k, e_x), est.At(k, e_x + 1)) - origin;
      const Eigen::Vector2d plan_rel = plan_I.head<2>() - origin;
      std::fprintf(out, "%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", t,
                   h.dot(base), l.dot(base), gt.At(r, c_z), h.dot(com_rel), l.dot(com_rel),
                   gt.At(r, c_comx + 2), l.dot(est_rel), est.At(k, e_x + 2), l.dot(plan_rel),
                   plan_I.z(), std::isnan(margin) ? 0.0 : margin);
      const double yaw = Heading(R);
      const Eigen::Vector2d hb(std::cos(yaw), std::sin(yaw)), lb(-hb.y(), hb.x());
      for (int i = 0; i < legs; ++i) {
        Eigen::Vector2d rel = Eigen::Vector2d::Zero();
        if (i < static_cast<int>(feet.size())) rel = feet[i].head<2>() - xy(r);
        std::fprintf(out, ",%d,%.5f,%.5f,%.2f", phase_at(r, i), hb.dot(rel), lb.dot(rel),
                     gt.At(r, fz_col[i]));
      }
      // The heading, desired (the plan, placed by the estimate) and true, unwrapped from the
      // initial heading (Fig. 6).
      const Eigen::Quaterniond q_CBd(plan.At(k, p_q), plan.At(k, p_q + 1), plan.At(k, p_q + 2),
                                     plan.At(k, p_q + 3));
      const double yaw_d = Heading(R_IC * q_CBd.normalized().toRotationMatrix());
      std::fprintf(out, ",%.5f,%.5f\n",
                   heading[r] + std::remainder(yaw_d - heading[r], 2.0 * kPi) - heading0,
                   heading[r] - heading0);
    }
    if (out) std::fclose(out);
    v["com_support_margin"] = supported_rows ? min_margin : 0.0;
    v["three_foot_support_rows"] = static_cast<double>(supported_rows);
  }

  const std::string host = info.report_dir + "/host_summary.json";
  v["loop_compute_p50_us"] = JsonNumber(host, "compute_p50_us", -1);
  v["loop_compute_p99_us"] = JsonNumber(host, "compute_p99_us", -1);
  v["loop_period_p99_us"] = JsonNumber(host, "period_p99_us", -1);
  v["loop_overruns"] = JsonNumber(host, "overruns", -1);
  v["real_time_factor"] = JsonNumber(info.report_dir + "/sim_summary.json", "real_time_factor", -1);
  // Readers of the ground-truth topic at the end of the run: the host must not be one.
  v["ground_truth_readers"] =
      JsonNumber(info.report_dir + "/sim_summary.json", "ground_truth_readers", -1);
  v["fell"] = m.fell ? 1.0 : 0.0;
  return m;
}

}  // namespace skate::tools
