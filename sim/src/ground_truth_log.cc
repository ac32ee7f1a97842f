#include "skate/sim/ground_truth_log.h"

#include <stdexcept>

#include "skate/evaluation/log_schema.h"

namespace skate::sim {
namespace {

void Append(double v, std::string* out) { evaluation::logs::AppendNumber(v, out); }

void Append3(const Eigen::Vector3d& v, std::string* out) {
  for (int i = 0; i < 3; ++i) Append(v[i], out);
}

}  // namespace

std::string GroundTruthLog::Header(const RobotModel& model) {
  std::vector<std::string> joints, legs;
  for (const RobotJoint& j : model.joints()) joints.push_back(j.name);
  for (const RobotLeg& leg : model.legs()) legs.push_back(leg.name);
  return evaluation::logs::Header(evaluation::logs::ground_truth::kLog, joints, legs);
}

// The columns of evaluation::logs::ground_truth, in that order (a unit test reads a row back
// through the schema).
void GroundTruthLog::AppendRow(const GroundTruth& gt, std::string* out) {
  out->append(std::to_string(gt.step));
  Append(gt.time, out);
  Append3(gt.p_IB_I, out);
  for (double v : {gt.q_IB.w(), gt.q_IB.x(), gt.q_IB.y(), gt.q_IB.z()}) Append(v, out);
  Append3(gt.v_IB_I, out);
  Append3(gt.w_IB_I, out);
  Append3(gt.p_ICom_I, out);
  Append3(gt.L_I, out);
  Append3(gt.f_contact_I, out);
  for (const Eigen::VectorXd* v : {&gt.q, &gt.qd, &gt.tau_commanded, &gt.tau_applied}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) Append((*v)[i], out);
  }
  for (size_t l = 0; l < gt.legs.size(); ++l) {
    Append(gt.legs[l].in_contact ? 1.0 : 0.0, out);
    Append3(gt.legs[l].f_I, out);
    Append(gt.wheel_qd[static_cast<Eigen::Index>(l)], out);
    double glide = 0.0, claw = 0.0;
    for (const PrimitiveContact& c : gt.legs[l].primitives) {
      (c.kind == SkatePrimitive::Kind::kClaw ? claw : glide) += c.f_normal;
    }
    Append(glide, out);
    Append(claw, out);
    Append(gt.wheel_lock[static_cast<Eigen::Index>(l)], out);
  }
  Append(gt.positive_work, out);
  Append(gt.terrain_z, out);
  Append3(gt.n_terrain_I, out);
  out->push_back('\n');
}

GroundTruthLog::GroundTruthLog(const std::string& path, const RobotModel& model, int every_n_steps)
    : every_n_steps_(every_n_steps < 1 ? 1 : every_n_steps) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr)
    throw std::runtime_error("cannot write the ground-truth log '" + path + "'");
  // A large buffer written out by Flush() (once per control step, by the simulated robot), so
  // that a simulator killed with SIGKILL leaves whole rows.
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  const std::string header = Header(model);
  std::fputs(header.c_str(), file_);
  row_.reserve(4096);
}

GroundTruthLog::~GroundTruthLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void GroundTruthLog::Write(const GroundTruth& gt) {
  if (file_ == nullptr || gt.step % every_n_steps_ != 0) return;
  row_.clear();
  AppendRow(gt, &row_);
  std::fwrite(row_.data(), 1, row_.size(), file_);
}

void GroundTruthLog::Flush() {
  if (file_ != nullptr) std::fflush(file_);
}

void GroundTruthLog::Close() {
  if (file_ == nullptr) return;
  const bool ok = !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw std::runtime_error("writing the ground-truth log failed (disk full?)");
}

}  // namespace skate::sim
