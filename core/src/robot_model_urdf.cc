// Building a RobotModel from a URDF and the robot config's legs and skate mounts: parsing,
// the checks that name the file and line, the merged rigid bodies. The model's kinematics and
// dynamics are in robot_model.cc.
#include "skate/model/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <tinyxml2.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/math/so3.h"
#include "urdf_pose.h"

namespace skate {
namespace {

// Adds a rigid mass (COM p_BS, inertia I_S about the COM, both in B) to a body.
void AddMass(RobotBody* body, double mass, const Eigen::Vector3d& p_BS,
             const Eigen::Matrix3d& I_S) {
  if (mass <= 0.0) return;
  const double m_total = body->mass + mass;
  const Eigen::Vector3d com = (body->mass * body->p_BkS_Bk + mass * p_BS) / m_total;
  auto shifted = [&com](double m, const Eigen::Vector3d& p, const Eigen::Matrix3d& I) {
    const Eigen::Vector3d d = p - com;  // parallel-axis theorem
    return Eigen::Matrix3d(I +
                           m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  body->I_S_Bk = shifted(body->mass, body->p_BkS_Bk, body->I_S_Bk) + shifted(mass, p_BS, I_S);
  body->p_BkS_Bk = com;
  body->mass = m_total;
}

// Physical bounds of a URDF's numbers: beyond them the model's sums overflow (a mass of 1e308
// on two links is an infinite total mass, a COM of NaN) and the controller would get NaN.
constexpr double kMaxLength = 1e3;   // m, |origin xyz|
constexpr double kMaxMass = 1e6;     // kg, per link
constexpr double kMaxInertia = 1e6;  // kg·m², |I_ij|

bool FiniteBelow(double v, double max) { return std::isfinite(v) && std::abs(v) <= max; }

// Line numbers of <link>/<joint> elements by name, from the tinyxml2 parse: urdfdom has none.
std::map<std::string, int> ElementLines(const tinyxml2::XMLDocument& doc, const char* element) {
  std::map<std::string, int> lines;
  if (const tinyxml2::XMLElement* robot = doc.RootElement()) {
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement(element); e != nullptr;
         e = e->NextSiblingElement(element)) {
      if (const char* name = e->Attribute("name")) lines.emplace(name, e->GetLineNum());
    }
  }
  return lines;
}

// A joint whose child is its own parent, or a link that is the child of two joints, is not a
// tree: urdfdom links such a model into a cycle of shared pointers and leaks it when it then
// refuses the file (LeakSanitizer in the URDF fuzz target). Refused here first, with the line.
void CheckTree(const std::string& file, const tinyxml2::XMLDocument& doc) {
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr) return;
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* parent = j->FirstChildElement("parent");
    const tinyxml2::XMLElement* child = j->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (parent_link == nullptr || child_link == nullptr) continue;  // urdfdom's to report
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    const std::string where = "<joint name=\"" + name + "\">";
    if (std::string(parent_link) == child_link) {
      throw ConfigError(file, j->GetLineNum(), where,
                        std::string("link '") + child_link + "' is its own parent");
    }
    const auto [it, inserted] = parent_joint.emplace(child_link, name);
    if (!inserted) {
      throw ConfigError(file, j->GetLineNum(), where,
                        std::string("link '") + child_link + "' is already the child of joint '" +
                            it->second + "' (a URDF is a tree)");
    }
  }
}

// Throws unless the pose is finite and within kMaxLength.
void CheckPose(const std::string& file, int line, const std::string& element,
               const urdf::Pose& pose, const char* what) {
  const urdf::Vector3& p = pose.position;
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  if (!FiniteBelow(p.x, kMaxLength) || !FiniteBelow(p.y, kMaxLength) ||
      !FiniteBelow(p.z, kMaxLength) || !std::isfinite(x + y + z + w)) {
    throw ConfigError(file, line, element,
                      std::string(what) + ": expected a finite origin within " +
                          std::to_string(static_cast<int>(kMaxLength)) + " m");
  }
}

// The pose of a leg's skate mount M in its foot frame F, given R_BF at the nominal stance and
// the leg's abduction `roll` (skate/config/robot_config.h says what a levelled mount is).
Eigen::Isometry3d MountPose(const SkateMount& mount, const Eigen::Matrix3d& R_BF, double roll) {
  Eigen::Isometry3d X_FM = Eigen::Isometry3d::Identity();
  X_FM.translation() = mount.p_FM_F;
  if (!mount.level) {
    X_FM.linear() = (Eigen::AngleAxisd(mount.rpy_FM.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(mount.rpy_FM.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(mount.rpy_FM.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    return X_FM;
  }
  const Eigen::Matrix3d R_BM = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d R_FM = R_BF.transpose() * R_BM;
  // Level to rounding (a URDF that levels its foot frames, as the shipped ones): F itself, so
  // that its figures stay bit for bit what they were before mounts existed.
  constexpr double kRounding = 1e-12;
  if ((R_FM - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kRounding) X_FM.linear() = R_FM;
  return X_FM;
}

// A joint whose axis at the nominal stance is within ≈ 11° of the torso's x axis abducts its leg.
constexpr double kAbductionAxis = 0.98;

struct TempJoint {
  urdf::JointConstSharedPtr urdf;
  int parent_temp_body;  // temp body index of the parent (0 = base)
  Eigen::Isometry3d X_PJ;
};

}  // namespace

RobotModel RobotModel::FromUrdf(const std::string& file, const std::vector<LegConfig>& legs,
                                const std::vector<FrameMass>& extra_masses) {
  // tinyxml2 first, for a line number on malformed XML (urdfdom only logs) and the lines of
  // the links and joints.
  std::map<std::string, int> link_lines, joint_lines;
  {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
      throw ConfigError(file, doc.ErrorLineNum(), "",
                        std::string("cannot read URDF: ") + (doc.ErrorStr() ? doc.ErrorStr() : ""));
    }
    link_lines = ElementLines(doc, "link");
    joint_lines = ElementLines(doc, "joint");
    CheckTree(file, doc);
  }
  auto line_of = [](const std::map<std::string, int>& lines, const std::string& name) {
    const auto it = lines.find(name);
    return it == lines.end() ? 0 : it->second;
  };
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(file);
  if (!urdf_model) {
    throw ConfigError(file, 0, "<robot>",
                      "not a valid URDF (urdfdom rejected it; run check_urdf for details)");
  }
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw ConfigError(file, 0, "<robot>", "URDF has no root link");

  RobotModel model;
  model.name_ = urdf_model->getName();

  // Pass 1: walk the tree from the root (the floating base); fixed joints merge into their
  // parent body, revolute/continuous joints start a body (temporary indices, DFS order).
  struct LinkPlace {
    int temp_body;
    Eigen::Isometry3d X_BL;
  };
  std::map<std::string, LinkPlace> place;
  std::vector<TempJoint> temp_joints;
  std::vector<RobotBody> temp_bodies(1);
  temp_bodies[0].link = root->name;
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  place[root->name] = {0, Eigen::Isometry3d::Identity()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    const LinkPlace lp = place.at(link->name);
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      const std::string where = "<link name=\"" + link->name + "\">";
      const int line = line_of(link_lines, link->name);
      CheckPose(file, line, where, in.origin, "<inertial>");
      if (!std::isfinite(in.mass) || in.mass < 0.0 || in.mass > kMaxMass) {
        throw ConfigError(file, line, where,
                          "<mass value=\"" + std::to_string(in.mass) + "\">: expected 0 to " +
                              std::to_string(static_cast<int>(kMaxMass)) + " kg");
      }
      for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}) {
        if (!FiniteBelow(v, kMaxInertia)) {
          throw ConfigError(file, line, where,
                            "<inertia>: expected finite values within " +
                                std::to_string(static_cast<int>(kMaxInertia)) + " kg m^2");
        }
      }
      if (in.ixx < 0.0 || in.iyy < 0.0 || in.izz < 0.0) {
        throw ConfigError(file, line, where, "<inertia>: expected ixx, iyy, izz >= 0");
      }
      const Eigen::Isometry3d X_BIn = lp.X_BL * internal::ToIsometry(link->inertial->origin);
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      AddMass(&temp_bodies[lp.temp_body], in.mass, X_BIn.translation(),
              X_BIn.linear() * I * X_BIn.linear().transpose());
    }
    model.frames_.push_back({link->name, lp.temp_body, lp.X_BL});
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_model->getLink(joint->child_link_name);
      CheckPose(file, line_of(joint_lines, joint->name), "<joint name=\"" + joint->name + "\">",
                joint->parent_to_joint_origin_transform, "<origin>");
      const Eigen::Isometry3d X_BJ =
          lp.X_BL * internal::ToIsometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          place[child->name] = {lp.temp_body, X_BJ};
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          temp_joints.push_back({joint, lp.temp_body, X_BJ});
          temp_bodies.emplace_back();
          temp_bodies.back().link = child->name;
          place[child->name] = {static_cast<int>(temp_bodies.size()) - 1,
                                Eigen::Isometry3d::Identity()};
          break;
        }
        default:
          throw ConfigError(file, 0, "<joint name=\"" + joint->name + "\">",
                            "unsupported joint type: expected revolute, continuous or fixed");
      }
      stack.push_back(child);
    }
  }

  // Pass 2: order joints leg by leg, hip to foot (the order of every joint vector).
  auto find_frame = [&model](const std::string& name) {
    for (size_t i = 0; i < model.frames_.size(); ++i) {
      if (model.frames_[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  std::vector<int> new_index(temp_joints.size(), -1);
  std::vector<int> order;
  std::vector<std::vector<int>> leg_temp_joints;
  for (const LegConfig& leg : legs) {
    const int f = find_frame(leg.foot_frame);
    if (f < 0) {
      throw ConfigError(
          file, 0, "",
          "leg '" + leg.name + "': foot frame '" + leg.foot_frame + "' is not a link of the URDF");
    }
    std::vector<int> chain;
    for (int b = model.frames_[f].body; b != 0; b = temp_joints[b - 1].parent_temp_body) {
      chain.push_back(b - 1);
    }
    std::reverse(chain.begin(), chain.end());
    if (chain.empty()) {
      throw ConfigError(file, 0, "",
                        "leg '" + leg.name + "': foot frame '" + leg.foot_frame +
                            "' is rigidly attached to the base");
    }
    if (static_cast<int>(chain.size()) > kMaxLegJoints) {
      throw ConfigError(file, 0, "",
                        "leg '" + leg.name + "' has " + std::to_string(chain.size()) +
                            " joints; at most " + std::to_string(kMaxLegJoints) + " are supported");
    }
    if (leg.nominal_joint_positions.size() != static_cast<Eigen::Index>(chain.size())) {
      throw ConfigError(
          file, 0, "",
          "leg '" + leg.name + "' has " + std::to_string(chain.size()) +
              " joints from the base to '" + leg.foot_frame + "', but the config gives " +
              std::to_string(leg.nominal_joint_positions.size()) + " nominal joint positions");
    }
    for (int t : chain) {
      if (new_index[t] >= 0) {
        throw ConfigError(file, 0, "",
                          "joint '" + temp_joints[t].urdf->name + "' belongs to more than one leg");
      }
      new_index[t] = static_cast<int>(order.size());
      order.push_back(t);
    }
    leg_temp_joints.push_back(chain);
  }
  for (size_t t = 0; t < temp_joints.size(); ++t) {
    if (new_index[t] < 0) {
      throw ConfigError(file, 0, "<joint name=\"" + temp_joints[t].urdf->name + "\">",
                        "movable joint is on no leg's chain from the base to its foot frame");
    }
  }

  // Build the final arrays (body index = joint index + 1).
  auto new_body = [&new_index](int temp_body) {
    return temp_body == 0 ? 0 : new_index[temp_body - 1] + 1;
  };
  model.bodies_.resize(temp_bodies.size());
  model.bodies_[0] = temp_bodies[0];
  for (size_t j = 0; j < order.size(); ++j) {
    const TempJoint& tj = temp_joints[order[j]];
    RobotJoint joint;
    joint.name = tj.urdf->name;
    joint.body = static_cast<int>(j) + 1;
    joint.parent = new_body(tj.parent_temp_body);
    if (joint.parent >= joint.body) {
      throw ConfigError(file, 0, "<joint name=\"" + joint.name + "\">",
                        "its parent joint comes later in the leg order");
    }
    joint.X_PJ = tj.X_PJ;
    const auto& a = tj.urdf->axis;
    joint.axis_J = Eigen::Vector3d(a.x, a.y, a.z);
    const double axis_norm = joint.axis_J.norm();
    if (!std::isfinite(axis_norm) || axis_norm < 1e-9) {
      throw ConfigError(file, line_of(joint_lines, joint.name),
                        "<joint name=\"" + joint.name + "\">",
                        "<axis>: expected a finite axis of non-zero length");
    }
    joint.axis_J.normalize();
    if (tj.urdf->limits) {
      if (tj.urdf->type == urdf::Joint::REVOLUTE) {
        joint.lower = tj.urdf->limits->lower;
        joint.upper = tj.urdf->limits->upper;
        // The HAL's safety layer clamps q_d to [lower, upper]: an empty range is no limit.
        if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) ||
            joint.lower > joint.upper) {
          throw ConfigError(file, line_of(joint_lines, joint.name),
                            "<joint name=\"" + joint.name + "\">",
                            "<limit>: expected finite lower <= upper");
        }
      }
      joint.effort = tj.urdf->limits->effort;
      joint.velocity = tj.urdf->limits->velocity;
    }
    if (joint.effort <= 0.0 || joint.velocity <= 0.0) {
      throw ConfigError(file, 0, "<joint name=\"" + joint.name + "\">",
                        "expected <limit effort=\"...\" velocity=\"...\"> with positive values "
                        "(the actuator's torque and speed limits)");
    }
    if (tj.urdf->dynamics) joint.damping = tj.urdf->dynamics->damping;
    model.joints_.push_back(joint);
    model.bodies_[joint.body] = temp_bodies[order[j] + 1];
  }
  for (RobotFrame& f : model.frames_) f.body = new_body(f.body);

  for (size_t l = 0; l < legs.size(); ++l) {
    RobotLeg leg;
    leg.name = legs[l].name;
    for (int t : leg_temp_joints[l]) leg.joints.push_back(new_index[t]);
    leg.foot_frame = find_frame(legs[l].foot_frame);
    leg.nominal_q = legs[l].nominal_joint_positions;
    if (model.joints_[leg.joints.front()].parent != 0) {
      throw ConfigError(file, 0, "", "leg '" + leg.name + "': its first joint is not on the base");
    }
    model.legs_.push_back(std::move(leg));
  }

  // Each leg's foot frame becomes its skate mount M (the frame every skate model poses in).
  {
    RobotData data = model.MakeData();
    const Eigen::VectorXd q = model.NominalJointPositions();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
    std::vector<Eigen::Isometry3d> X_FM;
    for (size_t l = 0; l < legs.size(); ++l) {
      // The leg's abduction: its joints about the torso's x axis (the foot frame's own
      // orientation, pitched with the shank or yawed, says nothing about it).
      double roll = 0.0;
      for (int j : model.legs_[l].joints) {
        const double along_x = data.axis_I[static_cast<size_t>(j)].x();
        if (std::abs(along_x) > kAbductionAxis) roll += along_x * q[j];
      }
      X_FM.push_back(MountPose(legs[l].mount,
                               model.FramePose(data, model.legs_[l].foot_frame).linear(), roll));
    }
    for (size_t l = 0; l < legs.size(); ++l) {
      RobotFrame& foot = model.frames_[model.legs_[l].foot_frame];
      foot.X_BkF = foot.X_BkF * X_FM[l];
    }
  }

  for (const FrameMass& m : extra_masses) {
    const int f = m.frame.empty() ? 0 : find_frame(m.frame);  // frames_[0]: the root link
    if (f < 0)
      throw ConfigError(file, 0, "", "cannot mount a mass on unknown frame '" + m.frame + "'");
    const RobotFrame& frame = model.frames_[f];
    const Eigen::Matrix3d& R = frame.X_BkF.linear();
    AddMass(&model.bodies_[frame.body], m.mass, frame.X_BkF * m.p_FS_F,
            R * m.I_S_F * R.transpose());
  }
  for (const RobotBody& b : model.bodies_) model.total_mass_ += b.mass;
  if (!(model.total_mass_ > 0.0)) {
    throw ConfigError(file, 0, "<robot>", "the robot has no mass (no <inertial> with a mass > 0)");
  }
  return model;
}

}  // namespace skate
