#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "skate/config/config_error.h"
#include "skate/config/robot_config.h"
#include "skate/math/so3.h"
#include "skate/model/robot_model.h"

namespace skate {
namespace {

using ::testing::HasSubstr;

const std::string kRobots = std::string(SKATE_SOURCE_DIR) + "/configs/robots/";

std::vector<LegConfig> AnymalLegs() {
  auto leg = [](const char* name, double haa, double hfe, double kfe) {
    LegConfig l;
    l.name = name;
    l.foot_frame = std::string(name) + "_FOOT";
    l.nominal_joint_positions = Eigen::Vector3d(haa, hfe, kfe);
    return l;
  };
  return {leg("LF", 0.03, 0.4, -0.8), leg("RF", -0.03, 0.4, -0.8), leg("LH", 0.03, -0.4, 0.8),
          leg("RH", -0.03, -0.4, 0.8)};
}

RobotModel AnymalB(const std::vector<FrameMass>& extra = {}) {
  return RobotModel::FromUrdf(kRobots + "anymal_b.urdf", AnymalLegs(), extra);
}

Eigen::Isometry3d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), 0.5 + u(rng));
  return X;
}

Eigen::VectorXd RandomJoints(const RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  Eigen::VectorXd q = model.NominalJointPositions();
  for (int i = 0; i < q.size(); ++i) q[i] += u(rng);
  return q;
}

// Moves the generalized coordinates by eps along velocity coordinate i (base angular
// velocity in I: R ← Exp(eps e) R).
void Perturb(int i, double eps, Eigen::Isometry3d* X_IB, Eigen::VectorXd* q) {
  if (i < 3) {
    X_IB->translation()[i] += eps;
  } else if (i < 6) {
    X_IB->linear() =
        QuaternionExp(eps * Eigen::Vector3d::Unit(i - 3)).toRotationMatrix() * X_IB->linear();
  } else {
    (*q)[i - 6] += eps;
  }
}

TEST(RobotModel, StructureOfAnymalB) {
  const RobotModel model = AnymalB();
  EXPECT_EQ(model.num_joints(), 12);
  EXPECT_EQ(model.num_velocities(), 18);
  EXPECT_EQ(model.num_bodies(), 13);
  EXPECT_EQ(model.num_legs(), 4);
  const char* order[] = {"LF_HAA", "LF_HFE", "LF_KFE", "RF_HAA", "RF_HFE", "RF_KFE",
                         "LH_HAA", "LH_HFE", "LH_KFE", "RH_HAA", "RH_HFE", "RH_KFE"};
  for (int j = 0; j < 12; ++j) EXPECT_EQ(model.joints()[j].name, order[j]);
  // 16.8 base + 4 × (1.425 + 1.635 + 0.207 + 0.140); the fixed foot links merge into the shank.
  EXPECT_NEAR(model.total_mass(), 16.8 + 4 * 3.407, 1e-9);
  EXPECT_EQ(model.joints()[0].effort, 40.0);
  EXPECT_EQ(model.joints()[0].velocity, 12.0);
  EXPECT_GE(model.FrameIndex("LF_FOOT"), 0);
  EXPECT_EQ(model.frames()[model.FrameIndex("LF_FOOT")].body, 3);  // rides on LF_SHANK
}

TEST(RobotModel, NominalStanceFootPositionMatchesHandComputation) {
  const RobotModel model = AnymalB();
  // LF with HAA = 0, HFE = 0.4, KFE = -0.8, from the URDF offsets, by hand:
  // HFE = HAA + (0.0635, 0.041, 0); knee = HFE + R_y(0.4) (0, 0.109, -0.25);
  // foot = knee + R_y(0.4 - 0.8) (0.1, -0.02, -0.32125), R_y(a) (x, y, z) =
  // (x cos a + z sin a, y, -x sin a + z cos a).
  auto Ry = [](double a, const Eigen::Vector3d& v) {
    return Eigen::Vector3d(v.x() * std::cos(a) + v.z() * std::sin(a), v.y(),
                           -v.x() * std::sin(a) + v.z() * std::cos(a));
  };
  const Eigen::Vector3d hfe =
      Eigen::Vector3d(0.277, 0.116, 0.0) + Eigen::Vector3d(0.0635, 0.041, 0);
  const Eigen::Vector3d knee = hfe + Ry(0.4, Eigen::Vector3d(0, 0.109, -0.25));
  const Eigen::Vector3d foot = knee + Ry(-0.4, Eigen::Vector3d(0.1, -0.02, -0.32125));
  EXPECT_TRUE(model.FootPositionInBase(0, Eigen::Vector3d(0.0, 0.4, -0.8)).isApprox(foot, 1e-12))
      << model.FootPositionInBase(0, Eigen::Vector3d(0.0, 0.4, -0.8)).transpose() << " vs "
      << foot.transpose();
  // Numbers for the docs: (0.4604, 0.2460, -0.4872).
  EXPECT_NEAR(foot.x(), 0.4604, 1e-4);
  EXPECT_NEAR(foot.z(), -0.4872, 1e-4);
  // Mirror symmetry of the nominal stance.
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &data);
  const Eigen::Vector3d lf = model.FramePose(data, model.legs()[0].foot_frame).translation();
  const Eigen::Vector3d rh = model.FramePose(data, model.legs()[3].foot_frame).translation();
  EXPECT_TRUE(lf.isApprox(Eigen::Vector3d(-rh.x(), -rh.y(), rh.z()), 1e-12));
  // The foot frame is level with the base in the nominal stance (no pitch; HAA rolls it).
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(model.FramePose(data, model.legs()[leg].foot_frame).linear()(2, 0), 0.0, 1e-12);
  }
  // Whole-model FK agrees with the leg chain.
  EXPECT_TRUE(lf.isApprox(model.FootPositionInBase(0, Eigen::Vector3d(0.03, 0.4, -0.8)), 1e-12));
}

TEST(RobotModel, PointJacobianMatchesFiniteDifferences) {
  const RobotModel model = AnymalB();
  std::mt19937 rng(11);
  RobotData data = model.MakeData(), moved = model.MakeData();
  Eigen::MatrixXd J(3, model.num_velocities());
  const double eps = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X_IB = RandomPose(rng);
    const Eigen::VectorXd q = RandomJoints(model, rng);
    model.UpdateKinematics(X_IB, q, &data);
    for (int leg = 0; leg < model.num_legs(); ++leg) {
      const int frame = model.legs()[leg].foot_frame;
      const int body = model.frames()[frame].body;
      const Eigen::Vector3d p_FP_F(0.01, -0.02, -0.04);  // a contact point below the foot
      auto point = [&](const RobotData& d) {
        return Eigen::Vector3d(model.FramePose(d, frame) * p_FP_F);
      };
      model.PointJacobian(data, body, point(data), J);
      for (int i = 0; i < model.num_velocities(); ++i) {
        Eigen::Isometry3d Xp = X_IB, Xm = X_IB;
        Eigen::VectorXd qp = q, qm = q;
        Perturb(i, eps, &Xp, &qp);
        Perturb(i, -eps, &Xm, &qm);
        model.UpdateKinematics(Xp, qp, &moved);
        const Eigen::Vector3d pp = point(moved);
        model.UpdateKinematics(Xm, qm, &moved);
        const Eigen::Vector3d fd = (pp - point(moved)) / (2 * eps);
        EXPECT_LT((J.col(i) - fd).norm(), 1e-7) << "leg " << leg << " column " << i;
      }
    }
  }
}

TEST(RobotModel, GravityTermsMatchFiniteDifferencesOfPotentialEnergy) {
  const RobotModel model = AnymalB();
  std::mt19937 rng(12);
  RobotData data = model.MakeData(), moved = model.MakeData();
  const Eigen::Vector3d g_I(0, 0, -9.81);
  Eigen::VectorXd Q(model.num_velocities());
  // Σ_k m_k g·p_Sk; its gradient is Σ_k J_Skᵀ m_k g.
  auto work = [&](const RobotData& d) {
    double w = 0.0;
    for (int k = 0; k < model.num_bodies(); ++k)
      w += model.bodies()[k].mass * g_I.dot(d.p_ISk_I[k]);
    return w;
  };
  const double eps = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Isometry3d X_IB = RandomPose(rng);
    const Eigen::VectorXd q = RandomJoints(model, rng);
    model.UpdateKinematics(X_IB, q, &data);
    model.GravityGeneralizedForce(data, g_I, Q);
    EXPECT_TRUE(Q.head<3>().isApprox(model.total_mass() * g_I, 1e-12));
    for (int i = 0; i < model.num_velocities(); ++i) {
      Eigen::Isometry3d Xp = X_IB, Xm = X_IB;
      Eigen::VectorXd qp = q, qm = q;
      Perturb(i, eps, &Xp, &qp);
      Perturb(i, -eps, &Xm, &qm);
      model.UpdateKinematics(Xp, qp, &moved);
      const double wp = work(moved);
      model.UpdateKinematics(Xm, qm, &moved);
      EXPECT_NEAR(Q[i], (wp - work(moved)) / (2 * eps), 1e-6) << "coordinate " << i;
    }
  }
}

TEST(RobotModel, CenterOfMassJacobiansSumToTheWholeBody) {
  const RobotModel model = AnymalB();
  std::mt19937 rng(13);
  RobotData data = model.MakeData();
  model.UpdateKinematics(RandomPose(rng), RandomJoints(model, rng), &data);
  Eigen::MatrixXd J(3, model.num_velocities()),
      sum = Eigen::MatrixXd::Zero(3, model.num_velocities());
  for (int k = 0; k < model.num_bodies(); ++k) {
    model.PointJacobian(data, k, data.p_ISk_I[k], J);
    sum += model.bodies()[k].mass * J;
  }
  // The COM moves with the base's linear velocity one to one.
  EXPECT_TRUE(
      (sum.leftCols<3>() / model.total_mass()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < model.num_bodies(); ++k) p += model.bodies()[k].mass * data.p_ISk_I[k];
  EXPECT_TRUE(model.CenterOfMass(data).isApprox(p / model.total_mass(), 1e-12));
}

TEST(RobotModel, LegIkConverges) {
  const RobotModel model = AnymalB();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  int converged = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % 4;
    Eigen::Vector3d q_target = model.legs()[leg].nominal_q;
    for (int i = 0; i < 3; ++i) q_target[i] += u(rng);
    const Eigen::Vector3d target = model.FootPositionInBase(leg, q_target);
    Eigen::VectorXd q = model.legs()[leg].nominal_q;
    const double error = model.SolveLegIk(leg, target, q);
    if (error < 1e-6) ++converged;
    EXPECT_LT((model.FootPositionInBase(leg, q) - target).norm(), 1e-5);
  }
  EXPECT_EQ(converged, 200);
}

TEST(RobotModel, LegIkOfAnUnreachableTargetStaysFiniteAndReportsTheError) {
  const RobotModel model = AnymalB();
  Eigen::VectorXd q = model.legs()[0].nominal_q;
  const double error = model.SolveLegIk(0, Eigen::Vector3d(0.3, 0.2, -2.0), q);
  EXPECT_GT(error, 0.5);
  EXPECT_TRUE(q.allFinite());
  for (int i = 0; i < 3; ++i) {
    const RobotJoint& joint = model.joints()[model.legs()[0].joints[i]];
    EXPECT_GE(q[i], joint.lower);
    EXPECT_LE(q[i], joint.upper);
  }
}

TEST(RobotModel, ExtraMassesMoveTheTotals) {
  std::vector<FrameMass> skates;
  for (const char* foot : {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}) {
    FrameMass m;
    m.frame = foot;
    m.mass = 0.8;
    m.p_FS_F = Eigen::Vector3d(0, 0, -0.02);
    m.I_S_F = Eigen::Matrix3d::Identity() * 1e-4;
    skates.push_back(m);
  }
  const RobotModel bare = AnymalB(), skated = AnymalB(skates);
  EXPECT_NEAR(skated.total_mass() - bare.total_mass(), 3.2, 1e-12);
  RobotData a = bare.MakeData(), b = skated.MakeData();
  bare.UpdateKinematics(Eigen::Isometry3d::Identity(), bare.NominalJointPositions(), &a);
  skated.UpdateKinematics(Eigen::Isometry3d::Identity(), skated.NominalJointPositions(), &b);
  EXPECT_LT(skated.CenterOfMass(b).z(), bare.CenterOfMass(a).z());  // mass added low
}

TEST(RobotModel, TheSecondRobotIsDifferent) {
  const RobotModel c = RobotModel::FromUrdf(kRobots + "anymal_c.urdf", AnymalLegs());
  EXPECT_NEAR(c.total_mass(), 52.0, 1e-9);
  EXPECT_EQ(c.joints()[0].effort, 80.0);
  EXPECT_EQ(c.joints()[0].velocity, 7.5);
}

class BadUrdf : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    path_ = (std::filesystem::temp_directory_path() /
             ("skate_bad_" + std::to_string(::getpid()) + ".urdf"))
                .string();
    std::ofstream(path_) << text;
    return path_;
  }
  std::string path_;
};

TEST_F(BadUrdf, MalformedXmlGivesTheLine) {
  try {
    RobotModel::FromUrdf(Write("<robot name=\"r\">\n<link name=\"base\">\n</robot>\n"), {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);  // tinyxml2 names the line of the element left open
    EXPECT_THAT(e.what(), HasSubstr(path_));
  }
}

TEST_F(BadUrdf, UnknownFootFrameAndWrongNominalCount) {
  std::vector<LegConfig> legs = AnymalLegs();
  legs[1].foot_frame = "RF_TOE";
  try {
    RobotModel::FromUrdf(kRobots + "anymal_b.urdf", legs);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg 'RF': foot frame 'RF_TOE' is not a link of the URDF"));
  }
  legs = AnymalLegs();
  legs[0].nominal_joint_positions = Eigen::Vector2d(0.0, 0.4);
  try {
    RobotModel::FromUrdf(kRobots + "anymal_b.urdf", legs);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("leg 'LF' has 3 joints"));
    EXPECT_THAT(e.what(), HasSubstr("gives 2 nominal joint positions"));
  }
  legs = AnymalLegs();
  legs.pop_back();  // RH's joints are then on no leg
  try {
    RobotModel::FromUrdf(kRobots + "anymal_b.urdf", legs);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("<joint name=\"RH_HAA\">: movable joint is on no leg"));
  }
}

TEST_F(BadUrdf, PrismaticJointsAreNotSupported) {
  const std::string urdf = R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="slider"/>
  <joint name="s" type="prismatic"><parent link="base"/><child link="slider"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  try {
    RobotModel::FromUrdf(Write(urdf), {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("<joint name=\"s\">: unsupported joint type"));
  }
}

// Numbers urdfdom accepts but no robot has: refused with the line of their element (the
// URDF fuzz target found the model's totals overflowing to inf and NaN with them).
TEST_F(BadUrdf, NonPhysicalNumbersAreRefusedWithTheLine) {
  // One leg "L": a revolute joint from the base to its foot link.
  auto robot = [](const std::string& base_mass, const std::string& origin,
                  const std::string& limits) {
    return "<robot name=\"r\">\n"
           "<link name=\"base\"><inertial><mass value=\"" +
           base_mass +
           "\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
           "iyz=\"0\"/></inertial></link>\n"
           "<link name=\"foot\"/>\n"
           "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"foot\"/>\n"
           "  <origin xyz=\"" +
           origin + "\"/><axis xyz=\"1 0 0\"/><limit " + limits +
           " effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n";
  };
  const std::vector<LegConfig> legs = {{"L", "foot", Eigen::VectorXd::Zero(1), 1}};
  EXPECT_NO_THROW(
      RobotModel::FromUrdf(Write(robot("1", "0 0 0", "lower=\"-1\" upper=\"1\"")), legs));
  struct Case {
    std::string urdf, what;
    int line;
  };
  const std::vector<Case> cases = {
      {robot("1e308", "0 0 0", "lower=\"-1\" upper=\"1\""), "<link name=\"base\">: <mass", 2},
      {robot("-1", "0 0 0", "lower=\"-1\" upper=\"1\""), "<link name=\"base\">: <mass", 2},
      {robot("0", "0 0 0", "lower=\"-1\" upper=\"1\""), "the robot has no mass", 0},
      {robot("1", "1e308 0 0", "lower=\"-1\" upper=\"1\""),
       "<joint name=\"j\">: <origin>: expected a finite origin", 4},
      {robot("1", "0 0 0", "lower=\"1\" upper=\"-1\""),
       "<joint name=\"j\">: <limit>: expected finite lower <= upper", 4},
  };
  for (const Case& c : cases) {
    try {
      RobotModel::FromUrdf(Write(c.urdf), legs);
      ADD_FAILURE() << "accepted:\n" << c.urdf;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.what)) << c.urdf;
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
}

// A joint whose child is its parent, or a link with two parent joints, is refused before
// urdfdom sees it (urdfdom leaked the cyclic model it built: the URDF fuzz target).
TEST_F(BadUrdf, NotATreeIsRefusedWithTheLine) {
  const std::string link =
      "<link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" "
      "iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
      "<link name=\"a\"/>\n";
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>\n";
  };
  try {
    RobotModel::FromUrdf(Write("<robot name=\"r\">\n" + link + joint("j", "a", "a") + "</robot>\n"),
                         {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("<joint name=\"j\">: link 'a' is its own parent"));
    EXPECT_EQ(e.line(), 4);
  }
  try {
    RobotModel::FromUrdf(Write("<robot name=\"r\">\n" + link + joint("j", "base", "a") +
                               joint("k", "base", "a") + "</robot>\n"),
                         {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("<joint name=\"k\">: link 'a' is already the child of "
                                    "joint 'j'"));
    EXPECT_EQ(e.line(), 5);
  }
}

}  // namespace
}  // namespace skate
