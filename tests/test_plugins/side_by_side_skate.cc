// test::SideBySideSkate — a skate unlike the built-in ones, written against the SDK only: two
// coaxial passive wheels side by side under the foot (each on its own axle, `track` apart) and
// a push claw at the toe and the heel (mirrored: the toe claw on the hind legs, the heel claw on
// the front ones, as anymal_b_wheels.xml). The metrics and logs must hold for its geometry as
// for the built-in wheel's (issue: bring your own robot).
//
// Frames (Drake monogram notation, SI units): I inertial, B torso, C control frame, F the skate
// mount, W_i contact point, P a primitive, T the contact frame (x glide, y lateral, z normal).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/config/config_error.h"
#include "skate/config/parameter_reader.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"

namespace skate_test {

using skate::ContactConstraintRows;
using skate::ContactFrame;
using skate::LegPhase;
using skate::SkateGeometry;
using skate::SkatePrimitive;

class SideBySideSkate final : public skate::SkateModel {
 public:
  void Configure(const skate::PluginContext& context) override {
    const skate::ParameterReader& p = *context.params;
    auto fail = [&](const std::string& what) {
      throw skate::ConfigError(p.file(), p.line(), p.owner(), what);
    };
    radius_ = p.GetDouble("radius", 0.04, 0.005, 0.2, "m");
    const double width = p.GetDouble("width", 0.015, 0.002, 0.1, "m");
    const double track = p.GetDouble("track", 0.05, 0.005, 0.3, "m");
    const double mass = p.GetDouble("wheel_mass", 0.125, 0.001, 5.0, "kg");
    if (track < width + 0.002) fail("track must exceed the wheel width plus 2 mm");
    const std::string encoder = p.GetChoice("encoder", "inner", {"inner", "unmarked"});
    geometry_.model_name = "test::SideBySideSkate";
    geometry_.primitives.clear();
    const char* names[2] = {"left_wheel", "right_wheel"};
    for (int k = 0; k < 2; ++k) {
      SkatePrimitive wheel;
      wheel.kind = SkatePrimitive::Kind::kWheel;
      wheel.name = names[k];
      wheel.radius = radius_;
      wheel.width = width;
      wheel.mass = mass;
      const double radial = mass * (3.0 * radius_ * radius_ + width * width) / 12.0;
      wheel.I_P_P = Eigen::Vector3d(radial, 0.5 * mass * radius_ * radius_, radial);
      p_FA_F_[k] = Eigen::Vector3d(0.0, (k == 0 ? 0.5 : -0.5) * track, 0.0);
      wheel.X_FP.translation() = p_FA_F_[k];
      wheel.friction = p.GetDouble("friction", 0.8, 0.0, 2.0);
      wheel.rolling_resistance = p.GetDouble("rolling_resistance", 0.015, 0.0, 0.5);
      // The encoder on the inner wheel of each skate (mirrored left and right, as the claws are
      // front and hind): the legs' abduction loads the inner wheel and lifts the outer one.
      // "unmarked" leaves it ambiguous, for the tests of the refusal.
      if (encoder == "inner") {
        wheel.encoder =
            k == 0 ? SkatePrimitive::Encoder::kRightLegs : SkatePrimitive::Encoder::kLeftLegs;
      }
      geometry_.primitives.push_back(wheel);
    }
    claw_radius_ = 0.01;
    const double claw_friction = 0.8;
    for (int k = 0; k < 2; ++k) {
      SkatePrimitive claw;
      claw.kind = SkatePrimitive::Kind::kClaw;
      claw.name = k == 0 ? "toe_claw" : "heel_claw";
      p_FK_F_[k] = Eigen::Vector3d(k == 0 ? 0.07 : -0.07, 0.0, -0.02);
      claw.X_FP.translation() = p_FK_F_[k];
      claw.radius = claw_radius_;
      claw.friction = claw_friction;
      claw.end = k == 0 ? -1 : +1;  // toe on the hind legs, heel on the front ones
      geometry_.primitives.push_back(claw);
    }
    SkatePrimitive mount;
    mount.kind = SkatePrimitive::Kind::kMount;
    mount.name = "mount";
    mount.mass = 0.57;
    mount.X_FP.translation() = Eigen::Vector3d(0.0, 0.0, 0.01);
    mount.I_P_P = Eigen::Vector3d::Constant(mount.mass * 0.05 * 0.05 / 6.0);
    geometry_.primitives.push_back(mount);
    mu_lateral_ = p.GetDouble("mu_lateral", 0.5, 0.0, 0.8);
    mu_push_ = p.GetDouble("mu_push", 0.6, 0.0, claw_friction);
  }

  const SkateGeometry& Geometry() const override { return geometry_; }

  ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                              const skate::TerrainPlane& terrain, LegPhase phase) const override {
    const Eigen::Vector3d& n_I = terrain.n_I;
    ContactFrame c;
    c.R_IT = GlideFrame(R_IB, n_I);
    if (phase == LegPhase::kPush) {
      // The claw nearer the ground pushes.
      const Eigen::Vector3d toe = X_IF * p_FK_F_[0], heel = X_IF * p_FK_F_[1];
      c.p_IWi_I = (n_I.dot(heel) < n_I.dot(toe) ? heel : toe) - claw_radius_ * n_I;
      return c;
    }
    // Both wheels down: the pair carries the force anywhere on the axle between them; the
    // contact slides onto the lower wheel as the other lifts (fully at 1 cm).
    const Eigen::Vector3d axle_I = X_IF.linear().col(1);
    std::array<Eigen::Vector3d, 2> q;
    for (int k = 0; k < 2; ++k) q[k] = LowestPointOfRim(X_IF * p_FA_F_[k], axle_I, n_I);
    const double w_left = std::clamp(0.5 + 0.5 * n_I.dot(q[1] - q[0]) / 0.01, 0.0, 1.0);
    c.p_IWi_I = w_left * q[0] + (1.0 - w_left) * q[1];
    return c;
  }

  void ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                             ContactConstraintRows* rows) const override {
    const Eigen::Vector3d t = R_CT.col(0), l = R_CT.col(1), n = R_CT.col(2);
    rows->Clear();
    switch (phase) {
      case LegPhase::kStance:
        rows->AddEquality(t, 0.0);
        rows->AddInequality(l - mu_lateral_ * n, 0.0);
        rows->AddInequality(-l - mu_lateral_ * n, 0.0);
        break;
      case LegPhase::kPush: {
        const double mu_face = mu_push_ / std::sqrt(2.0);
        rows->AddInequality(t - mu_face * n, 0.0);
        rows->AddInequality(-t - mu_face * n, 0.0);
        rows->AddInequality(l - mu_face * n, 0.0);
        rows->AddInequality(-l - mu_face * n, 0.0);
        break;
      }
      case LegPhase::kSwing:
        return;
    }
    rows->AddInequality(-n, -5.0);
    rows->AddInequality(n, 400.0);
  }

  bool GlidesIn(LegPhase phase) const override { return phase == LegPhase::kStance; }

 private:
  Eigen::Vector3d LowestPointOfRim(const Eigen::Vector3d& c_I, const Eigen::Vector3d& axle_I,
                                   const Eigen::Vector3d& n_I) const {
    const Eigen::Vector3d down = n_I - n_I.dot(axle_I) * axle_I;
    const double norm = down.norm();
    if (norm < 1e-9) return c_I - radius_ * n_I;
    return c_I - radius_ * down / norm;
  }

  static Eigen::Matrix3d GlideFrame(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& n_I) {
    Eigen::Vector3d t = R_IB.col(0) - R_IB.col(0).dot(n_I) * n_I;
    if (t.norm() < 1e-9) t = R_IB.col(1).cross(n_I);
    t.normalize();
    Eigen::Matrix3d R_IT;
    R_IT.col(0) = t;
    R_IT.col(1) = n_I.cross(t);
    R_IT.col(2) = n_I;
    return R_IT;
  }

  SkateGeometry geometry_;
  std::array<Eigen::Vector3d, 2> p_FA_F_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> p_FK_F_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double radius_{0.04};
  double claw_radius_{0.01};
  double mu_lateral_{0.5};
  double mu_push_{0.6};
};

}  // namespace skate_test

SKATE_PLUGIN_LIBRARY("skate_test_side_by_side",
                     SKATE_PLUGIN_CLASS(skate_test::SideBySideSkate, "test::SideBySideSkate"))
