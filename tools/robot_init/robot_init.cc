#include "robot_init.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "skate/config/config_error.h"
#include "skate/config/parameter_reader.h"
#include "skate/config/robot_config.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/plugin/skate_model.h"
#include "skate/robot_setup.h"

namespace fs = std::filesystem;

namespace skate::robot_init {

bool ParseKneeLayout(const std::string& text, KneeLayout* layout) {
  static const std::map<std::string, KneeLayout> kNames = {{"auto", KneeLayout::kAuto},
                                                           {"x", KneeLayout::kX},
                                                           {"o", KneeLayout::kO},
                                                           {"backward", KneeLayout::kBackward},
                                                           {"forward", KneeLayout::kForward}};
  const auto it = kNames.find(text);
  if (it == kNames.end()) return false;
  *layout = it->second;
  return true;
}

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A candidate foot: a leaf link, the movable joints from the root to it.
struct Leaf {
  std::string link;
  std::vector<std::string> joints;
  int depth{0};  // links from the root
};

void CollectLeaves(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link,
                   std::vector<std::string> joints, int depth, std::vector<Leaf>* leaves) {
  if (link->child_joints.empty()) {
    leaves->push_back({link->name, joints, depth});
    return;
  }
  for (const urdf::JointSharedPtr& j : link->child_joints) {
    std::vector<std::string> next = joints;
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
      next.push_back(j->name);
    }
    CollectLeaves(model, model.getLink(j->child_link_name), next, depth + 1, leaves);
  }
}

// The legs: one per first movable joint below the root, its foot the leaf below it with the
// most movable joints (a link named *foot* first, then the deepest, then by name).
std::vector<Leaf> FindLegs(const std::string& file) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  if (!model || !model->getRoot()) {
    throw ConfigError(file, 0, "<robot>",
                      "not a valid URDF (urdfdom rejected it; run check_urdf for details)");
  }
  std::vector<Leaf> leaves;
  CollectLeaves(*model, model->getRoot(), {}, 0, &leaves);
  std::map<std::string, Leaf> by_first_joint;
  for (const Leaf& leaf : leaves) {
    if (leaf.joints.size() < 3) continue;  // a sensor or a tool, not a leg
    auto [it, fresh] = by_first_joint.emplace(leaf.joints.front(), leaf);
    if (fresh) continue;
    const Leaf& best = it->second;
    auto rank = [](const Leaf& l) {
      return std::make_tuple(l.joints.size(), Lower(l.link).find("foot") != std::string::npos,
                             l.depth);
    };
    if (rank(leaf) > rank(best) || (rank(leaf) == rank(best) && leaf.link < best.link)) {
      it->second = leaf;
    }
  }
  std::vector<Leaf> legs;
  for (auto& [first, leaf] : by_first_joint) legs.push_back(leaf);
  if (legs.size() != 4) {
    std::string found;
    for (const Leaf& l : legs) found += (found.empty() ? "" : ", ") + l.link;
    throw ConfigError(file, 0, "<robot>",
                      "expected a quadruped: four chains of at least three movable joints from "
                      "the root link '" +
                          model->getRoot()->name + "' to a leaf link, found " +
                          std::to_string(legs.size()) + (found.empty() ? "" : " (" + found + ")"));
  }
  return legs;
}

// The depth of the skate's rolling part below its mount, from the template's skate model.
double SkateDepth(const RobotConfig& template_config, const SkateModel& skate) {
  double depth = 0.0;
  bool any = false;
  for (const SkatePrimitive& p : skate.Geometry().primitives) {
    if (p.kind != SkatePrimitive::Kind::kWheel && p.kind != SkatePrimitive::Kind::kBlade &&
        p.kind != SkatePrimitive::Kind::kSphere) {
      continue;
    }
    depth = std::max(depth, -p.LowestZ(p.X_FP));
    any = true;
  }
  if (!any) {
    throw ConfigError(template_config.file, template_config.skate.params.line(), "<skate>",
                      "the template's skate has no rolling part (wheel, blade or foot sphere)");
  }
  return depth;
}

// The torso's own rotational inertia (the base body, every link fixed to it merged), about its
// COM, base frame, kg·m². What the virtual model's torque turns at the rates its damping acts
// on: the legs hang on joints about the roll and pitch axes (abduction, hip flexion) and do not
// turn with it. (With the whole robot's inertia instead, a robot with narrow hips still rocked on
// the scaled roll damping: lateral tracking 0.019 against 0.004.)
Eigen::Matrix3d TorsoInertia(const RobotModel& model) { return model.bodies()[0].I_S_Bk; }

struct Solution {
  Eigen::VectorXd q;
  bool converged{false};
  bool knee_backward{false};
};

// Damped least squares on the foot position over the leg's joints, clamped to the limits.
Solution SolveLeg(const RobotModel& model, int leg, const Eigen::Vector3d& target,
                  const Eigen::VectorXd& seed) {
  const RobotLeg& l = model.legs()[leg];
  const int n = static_cast<int>(l.joints.size());
  Eigen::VectorXd q_all = Eigen::VectorXd::Zero(model.num_joints());
  for (int i = 0; i < n; ++i) q_all[l.joints[i]] = seed[i];
  RobotData data = model.MakeData();
  Eigen::MatrixXd J(3, model.num_velocities()), J_leg(3, n);
  const int body = model.frames()[l.foot_frame].body;
  Solution s;
  constexpr int kIterations = 500;
  constexpr double kDamping = 1e-3;
  for (int it = 0; it < kIterations; ++it) {
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), q_all, &data);
    const Eigen::Vector3d p = model.FramePose(data, l.foot_frame).translation();
    const Eigen::Vector3d e = target - p;
    if (e.norm() < 1e-9) {
      s.converged = true;
      break;
    }
    model.PointJacobian(data, body, p, J);
    for (int i = 0; i < n; ++i) J_leg.col(i) = J.col(6 + l.joints[i]);
    const Eigen::Matrix3d A = J_leg * J_leg.transpose() + kDamping * Eigen::Matrix3d::Identity();
    const Eigen::VectorXd dq = J_leg.transpose() * A.ldlt().solve(e);
    for (int i = 0; i < n; ++i) {
      const RobotJoint& joint = model.joints()[l.joints[i]];
      const double step = std::clamp(dq[i], -0.2, 0.2);
      q_all[l.joints[i]] = std::clamp(q_all[l.joints[i]] + step, joint.lower, joint.upper);
    }
  }
  s.q.resize(n);
  for (int i = 0; i < n; ++i) s.q[i] = q_all[l.joints[i]];
  // The knee (the last joint) behind the line from the joint before it to the foot: backward.
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), q_all, &data);
  const Eigen::Vector3d hip = data.p_IJ_I[static_cast<size_t>(l.joints[n - 2])];
  const Eigen::Vector3d knee = data.p_IJ_I[static_cast<size_t>(l.joints[n - 1])];
  const Eigen::Vector3d foot = model.FramePose(data, l.foot_frame).translation();
  const double t =
      std::abs(foot.z() - hip.z()) > 1e-9 ? (knee.z() - hip.z()) / (foot.z() - hip.z()) : 0.5;
  s.knee_backward = knee.x() < hip.x() + t * (foot.x() - hip.x());
  return s;
}

// The first match of `pattern` in `text` replaced by `with`, taken literally.
void ReplaceFirst(std::string* text, const std::regex& pattern, const std::string& with) {
  std::smatch m;
  if (std::regex_search(*text, m, pattern)) {
    text->replace(static_cast<size_t>(m.position(0)), static_cast<size_t>(m.length(0)), with);
  }
}

std::string Numbers(const Eigen::VectorXd& v) {
  std::string s;
  char buffer[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buffer, sizeof(buffer), "%s%.4f", i ? " " : "",
                  std::abs(v[i]) < 5e-5 ? 0.0 : v[i]);
    s += buffer;
  }
  return s;
}

constexpr const char* kVmcController = "skate::VmcController";
constexpr const char* kSkatingPlanner = "skate::SkatingPlanner";

// Puts `lines` (commented <param> elements) first in the text's <element class="class_name">,
// after removing the params named in `replaced` from it. False when there is no such element.
bool InsertParams(const std::string& element_name, const std::string& class_name,
                  const std::string& replaced, const std::string& lines, std::string* text) {
  std::smatch m;
  // (Class names are letters, digits, '_' and "::": nothing a regex would read as syntax.)
  const std::regex open("<" + element_name + "\\s[^>]*?class=\"" + class_name + "\"[^>]*?(/?)>");
  if (!std::regex_search(*text, m, open)) return false;
  const size_t at = static_cast<size_t>(m.position(0));
  std::string element = m.str(0);
  size_t end = at + element.size();
  std::string body;
  const std::string close_tag = "</" + element_name + ">";
  if (m[1].length() > 0) {
    element.erase(element.size() - 2, 1);  // "/>" -> ">"
  } else {
    const size_t close = text->find(close_tag, end);
    if (close == std::string::npos) return false;
    body = text->substr(end, close - end);
    end = close + close_tag.size();
  }
  // Any attribute order; a <param> is always empty (robot.xsd).
  body = std::regex_replace(
      body, std::regex("\\n?[ \\t]*<param\\s[^>]*\\bname=\"(" + replaced + ")\"[^>]*/>"), "");
  if (body.find_first_not_of(" \t\n") == std::string::npos) body = "\n  ";
  text->replace(at, end - at, element + lines + body + close_tag);
  return true;
}

// The VMC's force gains scale with the mass, its torque gains with the inertia about each torso
// axis: the closed loop of the template's robot, kept. Writes force_gain_scale and
// torque_gain_scale into the controller element (times the template's own, if it set them).
bool ScaleVmcGains(const RobotConfig& templ, const Proposal& p, std::string* text) {
  const ParameterReader& params = templ.controller.params;
  const double force = params.GetDouble("force_gain_scale", 1.0) * p.mass / p.template_mass;
  const Eigen::Vector3d torque =
      Eigen::Vector3d(
          params.GetVector("torque_gain_scale", Eigen::VectorXd(Eigen::Vector3d::Ones())))
          .cwiseProduct(p.inertia.cwiseQuotient(p.template_inertia));
  char lines[1024];
  const int written = std::snprintf(
      lines, sizeof(lines),
      "\n    <!-- The gains below were tuned for the template's robot (%.2f kg, torso inertia\n"
      "         %.3f %.3f %.3f kg m2); this one has %.2f kg and a torso of %.3f %.3f %.3f:\n"
      "         force gains x mass ratio, torque gains x torso inertia ratio per axis keep the\n"
      "         torso's closed loop (written by skate robot init). -->\n"
      "    <param name=\"force_gain_scale\" value=\"%.4f\"/>\n"
      "    <param name=\"torque_gain_scale\" value=\"%.4f %.4f %.4f\"/>",
      p.template_mass, p.template_inertia.x(), p.template_inertia.y(), p.template_inertia.z(),
      p.mass, p.inertia.x(), p.inertia.y(), p.inertia.z(), force, torque.x(), torque.y(),
      torque.z());
  if (written < 0 || written >= static_cast<int>(sizeof(lines))) {
    throw std::logic_error("robot init: the gain-scale comment does not fit its buffer");
  }
  return InsertParams("controller", kVmcController, "force_gain_scale|torque_gain_scale", lines,
                      text);
}

// The skating planner's pushes and swings follow this robot's skates rather than the template
// robot's tuning: each push starts where the claw meets the ground (push_start claw), each swing
// lifts from where the skate is (swing_start_height measured). On the generated sample a push
// from the template's nominal stance bit only in its last centimetres on four robots of six,
// and the claws dragged at the start of every swing.
bool AdaptSkatingPlanner(std::string* text) {
  return InsertParams(
      "planner", kSkatingPlanner, "push_start|swing_start_height",
      "\n    <!-- For this robot's skates rather than the template robot's tuning (written by\n"
      "         skate robot init): each push starts where the claw meets the ground, each swing\n"
      "         lifts from where the skate is. -->\n"
      "    <param name=\"push_start\" value=\"claw\"/>\n"
      "    <param name=\"swing_start_height\" value=\"measured\"/>",
      text);
}

}  // namespace

Proposal ProposeRobotConfig(const Options& o, const std::string& output_path) {
  const std::string urdf = fs::absolute(o.urdf_file).lexically_normal().string();
  const RobotConfig templ = LoadRobotConfig(o.template_config);
  if (!(o.leg_extension > 0.3 && o.leg_extension < 1.0)) {
    throw std::invalid_argument("leg extension: expected a fraction in (0.3, 1)");
  }
  const std::vector<Leaf> leaves = FindLegs(urdf);

  // A model with the legs in any order and q = 0, to see where the feet are.
  std::vector<LegConfig> legs;
  for (size_t i = 0; i < leaves.size(); ++i) {
    LegConfig c;
    c.name = "leg" + std::to_string(i);
    c.foot_frame = leaves[i].link;
    c.nominal_joint_positions =
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(leaves[i].joints.size()));
    legs.push_back(c);
  }
  const RobotModel zero = RobotModel::FromUrdf(urdf, legs);
  RobotData data = zero.MakeData();
  zero.UpdateKinematics(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(zero.num_joints()),
                        &data);
  std::map<std::string, int> by_name;
  std::vector<Eigen::Vector3d> p0(leaves.size()), hip(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i) {
    p0[i] = zero.FramePose(data, zero.legs()[i].foot_frame).translation();
    hip[i] = data.p_IJ_I[static_cast<size_t>(zero.legs()[i].joints.front())];
    const std::string name =
        std::string(p0[i].y() > 0.0 ? "L" : "R") + (p0[i].x() > 0.0 ? "F" : "H");
    if (!by_name.emplace(name, static_cast<int>(i)).second) {
      throw ConfigError(urdf, 0, "<robot>",
                        "two feet (" + leaves[by_name[name]].link + ", " + leaves[i].link +
                            ") are on the " + name +
                            " side at q = 0: expected one foot per side, front and hind");
    }
  }
  PluginLoader loader;
  const ConfiguredRobot template_robot = ConfigureRobot(templ, loader, RobotParts::kSkateOnly);
  const double depth = SkateDepth(templ, *template_robot.skate);
  // The stance: feet at their footprint; one height for all (the lowest hip's extension).
  double foot_z = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < leaves.size(); ++i) {
    foot_z = std::min(foot_z, hip[i].z() - o.leg_extension * (hip[i].z() - p0[i].z()));
  }
  if (o.stance_height > 0.0) foot_z = -(o.stance_height - depth);

  Proposal out;
  out.base_height = depth - foot_z;
  std::vector<LegConfig> final_legs;
  for (const char* name : {"LF", "RF", "LH", "RH"}) {
    const int i = by_name.at(name);
    const bool front = name[1] == 'F';
    const Eigen::Vector3d target(p0[i].x(), p0[i].y(), foot_z);
    const int n = static_cast<int>(leaves[i].joints.size());
    Solution sides[2];  // [0]: seeded knee backward-ish, [1]: forward-ish
    for (int side = 0; side < 2; ++side) {
      Eigen::VectorXd seed = Eigen::VectorXd::Zero(n);
      const double s = side == 0 ? 1.0 : -1.0;
      seed[n - 2] = 0.5 * s;
      seed[n - 1] = -1.0 * s;
      sides[side] = SolveLeg(zero, i, target, seed);
      // Axis signs differ between robots: try the mirrored seed when it came out the other way.
      if (!sides[side].converged || sides[side].knee_backward != (side == 0)) {
        seed[n - 2] = -seed[n - 2];
        seed[n - 1] = -seed[n - 1];
        const Solution other = SolveLeg(zero, i, target, seed);
        if (other.converged && other.knee_backward == (side == 0)) sides[side] = other;
      }
    }
    bool want_backward = front;  // x
    switch (o.knees) {
      case KneeLayout::kAuto:
      case KneeLayout::kX:
        want_backward = front;
        break;
      case KneeLayout::kO:
        want_backward = !front;
        break;
      case KneeLayout::kBackward:
        want_backward = true;
        break;
      case KneeLayout::kForward:
        want_backward = false;
        break;
    }
    auto valid = [&](const Solution& s, bool backward) {
      return s.converged && s.knee_backward == backward;
    };
    const Solution* chosen = nullptr;
    if (valid(sides[want_backward ? 0 : 1], want_backward)) {
      chosen = &sides[want_backward ? 0 : 1];
    } else if (o.knees == KneeLayout::kAuto &&
               valid(sides[want_backward ? 1 : 0], !want_backward)) {
      chosen = &sides[want_backward ? 1 : 0];  // the limits allow only the other side
    }
    if (chosen == nullptr) {
      char where[96];
      std::snprintf(where, sizeof(where), "(%.3f, %.3f, %.3f) m", target.x(), target.y(),
                    target.z());
      throw ConfigError(urdf, 0, "<robot>",
                        std::string("leg ") + name + " (foot '" + leaves[i].link +
                            "'): no joint positions within the limits put its foot at " + where +
                            " with the knee " + (want_backward ? "backward" : "forward") +
                            (o.knees == KneeLayout::kAuto ? " or the other way" : "") +
                            ": change the stance (--extension, --height) or --knees");
    }
    ProposedLeg leg;
    leg.name = name;
    leg.foot_frame = leaves[i].link;
    leg.joints = leaves[i].joints;
    leg.q = chosen->q;
    leg.p_BF_B = target;
    leg.knee_backward = chosen->knee_backward;
    out.legs.push_back(leg);
  }

  // The torso's mass and inertia against the template robot's (skates on both): the template's
  // controller gains were tuned for its robot.
  for (const ProposedLeg& l : out.legs) {
    LegConfig c;
    c.name = l.name;
    c.foot_frame = l.foot_frame;
    c.nominal_joint_positions = l.q;
    final_legs.push_back(c);
  }
  const RobotModel robot = RobotModel::FromUrdf(
      urdf, final_legs, SkateMasses(template_robot.skate->Geometry(), final_legs));
  out.mass = robot.total_mass();
  out.inertia = TorsoInertia(robot).diagonal();
  out.template_mass = template_robot.model->total_mass();
  out.template_inertia = TorsoInertia(*template_robot.model).diagonal();

  // The config: the template's text with <urdf> and <legs> replaced.
  std::ifstream in(templ.file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path out_dir = fs::absolute(output_path).parent_path();
  const std::string urdf_rel = fs::relative(urdf, out_dir).string();
  const std::string robot_name = fs::path(output_path).stem().string();
  std::ostringstream legs_xml;
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "<!-- Legs found by the kinematic tree of %s; nominal joint positions by inverse\n"
      "       kinematics: each foot frame under its q = 0 position, %.3f m below the base "
      "origin,\n       the base %.3f m above flat ground (skate rolling part %.3f m below "
      "the foot frame). -->\n",
      fs::path(urdf).filename().c_str(), -foot_z, out.base_height, depth);
  legs_xml << line << "  <legs>\n";
  for (const ProposedLeg& l : out.legs) {
    std::string joints;
    for (const std::string& j : l.joints) joints += (joints.empty() ? "" : " ") + j;
    legs_xml << "    <!-- " << l.name << ": " << joints << ", knee "
             << (l.knee_backward ? "backward" : "forward") << " -->\n"
             << "    <leg name=\"" << l.name << "\" foot_frame=\"" << l.foot_frame
             << "\" nominal_joint_positions=\"" << Numbers(l.q) << "\"/>\n";
  }
  legs_xml << "  </legs>";
  const std::regex legs_block(R"(<legs[\s\S]*?</legs>)");
  const std::regex urdf_element(R"(<urdf\s+file="[^"]*"\s*/>)");
  const std::regex root_name(R"(<skate_robot\s+name="[^"]*")");
  if (!std::regex_search(text, legs_block) || !std::regex_search(text, urdf_element) ||
      !std::regex_search(text, root_name)) {
    throw ConfigError(templ.file, 0, "<skate_robot>",
                      "the template must have <skate_robot name=...>, <urdf file=\"...\"/> and "
                      "<legs>...</legs>");
  }
  ReplaceFirst(&text, legs_block, legs_xml.str());
  ReplaceFirst(&text, urdf_element, "<urdf file=\"" + urdf_rel + "\"/>");
  ReplaceFirst(&text, root_name, "<skate_robot name=\"" + robot_name + "\"");
  if (templ.controller.class_name == kVmcController) {
    out.gains_scaled = ScaleVmcGains(templ, out, &text);
  }
  if (templ.planner.class_name == kSkatingPlanner) {
    out.skating_adapted = AdaptSkatingPlanner(&text);
  }
  const std::string header =
      "<!-- Written by `skate robot init " + fs::path(urdf).filename().string() +
      "` from the template " + fs::path(templ.file).filename().string() +
      " (every element but <urdf> and <legs> is the template's" +
      std::string(out.gains_scaled ? ", the controller's gain scales set for this robot" : "") +
      std::string(out.skating_adapted ? ", the skating planner's push and swing starts" : "") +
      "). -->\n";
  const size_t decl = text.find("?>");
  text.insert(decl == std::string::npos ? 0 : text.find('\n', decl) + 1, header);
  out.config_text = text;
  return out;
}

}  // namespace skate::robot_init
