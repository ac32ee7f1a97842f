// inline::InlineSkate — an inline skate for Skate, written against the installed SDK only: two
// passive wheels in a row under the foot and a push claw ahead of them.
//
// One class serves both sides of the framework:
//   - the simulator reads Geometry() (Bullet-free primitives posed in the foot frame F) and
//     builds the colliders and the two passive axles from it;
//   - the controller asks ComputeContact() for the contact point W_i and the terrain-aligned
//     glide frame T, and ComputeConstraintRows() for the linear constraints on the contact
//     force: the friction triangle while gliding, the claw's friction pyramid while pushing.
//
// Frames (Drake monogram notation, SI units): I inertial, B torso, C control frame, F foot
// (where the skate mounts), W_i contact point, P a primitive, T the contact frame (x glide,
// y lateral, z terrain normal). p_FA_F is "position of A from F, expressed in F".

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

namespace inline_skate {

using skate::ConfigError;
using skate::ContactConstraintRows;
using skate::ContactFrame;
using skate::LegPhase;
using skate::ParameterReader;
using skate::PluginContext;
using skate::SkateGeometry;
using skate::SkatePrimitive;
using skate::TerrainPlane;

class InlineSkate final : public skate::SkateModel {
 public:
  // Configure time: parse and check every parameter, build the geometry. May allocate and
  // throw ConfigError; nothing after it may.
  void Configure(const PluginContext& context) override {
    const ParameterReader& p = *context.params;
    auto fail = [&](const std::string& what) {
      throw ConfigError(p.file(), p.line(), p.owner(), what);
    };

    radius_ = p.GetDouble("wheel_radius", 0.03, 0.005, 0.2, "m");
    const double width = p.GetDouble("wheel_width", 0.02, 0.002, 0.1, "m");
    const double wheel_mass = p.GetDouble("wheel_mass", 0.15, 0.001, 5.0, "kg");
    const double wheelbase = p.GetDouble("wheelbase", 0.07, 0.01, 0.5, "m");
    const double axle_height = p.GetDouble("axle_height", -0.01, -0.3, 0.3, "m");
    const double chassis_x = p.GetDouble("chassis_x", 0.0, -0.3, 0.3, "m");
    const double friction = p.GetDouble("friction", 0.8, 0.0, 2.0);
    const double rolling_resistance = p.GetDouble("rolling_resistance", 0.015, 0.0, 0.5);
    if (wheelbase < 2.0 * radius_ + 0.002) {
      fail("wheelbase (" + std::to_string(wheelbase) +
           " m) must exceed two wheel radii plus 2 mm, or the wheels would overlap");
    }

    // Both wheels: cylinders about P's y axis (= F's y), each on its own passive axle.
    geometry_.model_name = "inline::InlineSkate";
    geometry_.primitives.clear();
    const char* names[2] = {"front_wheel", "rear_wheel"};
    for (int k = 0; k < 2; ++k) {
      SkatePrimitive wheel;
      wheel.kind = SkatePrimitive::Kind::kWheel;
      wheel.name = names[k];
      wheel.radius = radius_;
      wheel.width = width;
      wheel.mass = wheel_mass;
      const double radial = wheel_mass * (3.0 * radius_ * radius_ + width * width) / 12.0;
      wheel.I_P_P = Eigen::Vector3d(radial, 0.5 * wheel_mass * radius_ * radius_, radial);
      p_FA_F_[k] = Eigen::Vector3d(chassis_x + (k == 0 ? 0.5 : -0.5) * wheelbase, 0.0, axle_height);
      wheel.X_FP.translation() = p_FA_F_[k];
      wheel.friction = friction;
      wheel.rolling_resistance = rolling_resistance;
      // The robot's wheel encoder (when it declares one) on the rear axle: with two wheels per
      // leg the skate must say which carries it; both roll on the ground, either would do.
      if (k == 1) wheel.encoder = SkatePrimitive::Encoder::kEveryLeg;
      geometry_.primitives.push_back(wheel);
    }

    // The claw: a sphere rigid with the foot, ahead of the front wheel and above the wheels'
    // lowest points, so it bites only when the foot pitches nose-down about the front axle.
    // Default: 7 cm ahead of the front axle with its tip 1 cm above the ground, which makes it
    // bite at the same pitch (about 0.14 rad) as the built-in wheel skate's claw.
    SkatePrimitive claw;
    claw.kind = SkatePrimitive::Kind::kClaw;
    claw.name = "claw";
    // x y z in F; GetVector with a default insists on as many numbers as the default has.
    const Eigen::VectorXd claw_position = p.GetVector(
        "claw_position", Eigen::VectorXd(p_FA_F_[0] + Eigen::Vector3d(0.07, 0.0, -0.01)));
    p_FK_F_ = claw_position;
    claw_radius_ = p.GetDouble("claw_radius", 0.01, 0.001, 0.1, "m");
    claw.radius = claw_radius_;
    claw.friction = p.GetDouble("claw_friction", 0.8, 0.0, 2.0);
    claw.X_FP.translation() = p_FK_F_;
    const double clearance = (p_FK_F_.z() - claw_radius_) - (axle_height - radius_);
    if (clearance <= 0.0) {
      fail("the claw reaches below the wheels (by " + std::to_string(-clearance) +
           " m): it would touch the ground while gliding");
    }
    if ((p_FK_F_ - p_FA_F_[0]).norm() < radius_ + claw_radius_) {
      fail("the claw overlaps the front wheel; move claw_position forward");
    }
    geometry_.primitives.push_back(claw);

    // The chassis: a rigid mass on the foot, no collider.
    SkatePrimitive mount;
    mount.kind = SkatePrimitive::Kind::kMount;
    mount.name = "chassis";
    mount.mass = p.GetDouble("chassis_mass", 0.52, 0.0, 20.0, "kg");
    mount.X_FP.translation() = Eigen::Vector3d(chassis_x, 0.0, 0.5 * axle_height);
    mount.I_P_P = mount.mass * Eigen::Vector3d(0.0005, 0.0025, 0.0025);  // a bar along x
    geometry_.primitives.push_back(mount);

    // The controller's estimates never exceed the physical friction the simulator uses.
    mu_lateral_ = p.GetDouble("mu_lateral", 0.8 * friction, 0.0, 2.0);
    mu_push_ = p.GetDouble("mu_push", 0.6, 0.0, 2.0);
    if (mu_lateral_ > friction) fail("mu_lateral must not exceed friction");
    if (mu_push_ > claw.friction) fail("mu_push must not exceed claw_friction");
    f_normal_min_ = p.GetDouble("normal_force_min", 5.0, 0.0, 1e4, "N");
    f_normal_max_ = p.GetDouble("normal_force_max", 400.0, 0.0, 1e5, "N");
    if (f_normal_max_ <= f_normal_min_) fail("expected normal_force_max > normal_force_min");
    blend_ = p.GetDouble("contact_blend", 0.02, 0.0, 1.0, "m");
  }

  const SkateGeometry& Geometry() const override { return geometry_; }

  // Real time from here on: no allocation, no exceptions, no locks, no I/O.
  ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                              const TerrainPlane& terrain, LegPhase phase) const override {
    const Eigen::Vector3d& n_I = terrain.n_I;
    ContactFrame c;
    c.R_IT = GlideFrame(R_IB, n_I);
    if (phase == LegPhase::kPush) {
      c.p_IWi_I = X_IF * p_FK_F_ - claw_radius_ * n_I;  // the claw tip's lowest point
      return c;
    }
    // The lowest point of each rim on the terrain. Both wheels down, the pair carries the force
    // anywhere between them: the contact is the point midway. As one wheel lifts the contact
    // slides onto the other, fully once it is contact_blend higher (0: always midway). The blend
    // is wide (2 cm) because the controller's glide spring pulls the contact point to its
    // reference: a point that jumped onto the lower wheel at a small pitch would move the foot
    // and pitch it further. Measured in inline_straight: 5 mm and 1 mm-scale blends glide faster
    // but let the claw touch while gliding; 2 cm keeps it clear.
    const Eigen::Vector3d axle_I = X_IF.linear().col(1);
    std::array<Eigen::Vector3d, 2> q;
    for (int k = 0; k < 2; ++k) q[k] = LowestPointOfRim(X_IF * p_FA_F_[k], axle_I, n_I);
    double w_front = 0.5;
    if (blend_ > 0.0) {
      w_front = std::clamp(0.5 + 0.5 * n_I.dot(q[1] - q[0]) / blend_, 0.0, 1.0);
    }
    c.p_IWi_I = w_front * q[0] + (1.0 - w_front) * q[1];
    return c;
  }

  void ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                             ContactConstraintRows* rows) const override {
    const Eigen::Vector3d t = R_CT.col(0), l = R_CT.col(1), n = R_CT.col(2);
    rows->Clear();
    switch (phase) {
      case LegPhase::kStance:
        // Friction triangle: the wheels roll freely along t (λ·t = 0) and hold sideways up
        // to μ_lat λ·n.
        rows->AddEquality(t, 0.0);
        rows->AddInequality(l - mu_lateral_ * n, 0.0);
        rows->AddInequality(-l - mu_lateral_ * n, 0.0);
        break;
      case LegPhase::kPush: {
        // Claw: the 4-face pyramid inscribed in the friction cone |λ_T| ≤ μ λ·n.
        const double mu_face = mu_push_ / std::sqrt(2.0);
        rows->AddInequality(t - mu_face * n, 0.0);
        rows->AddInequality(-t - mu_face * n, 0.0);
        rows->AddInequality(l - mu_face * n, 0.0);
        rows->AddInequality(-l - mu_face * n, 0.0);
        break;
      }
      case LegPhase::kSwing:
        return;  // no force: the controller leaves a swing leg out of the QP
    }
    // λ_N,min ≤ λ·n ≤ λ_N,max: keep the contact loaded, and within what the leg may push.
    rows->AddInequality(-n, -f_normal_min_);
    rows->AddInequality(n, f_normal_max_);
  }

  bool GlidesIn(LegPhase phase) const override { return phase == LegPhase::kStance; }

 private:
  // Lowest point, along n_I, of a rim of radius_ centred at c_I in the plane normal to axle_I.
  Eigen::Vector3d LowestPointOfRim(const Eigen::Vector3d& c_I, const Eigen::Vector3d& axle_I,
                                   const Eigen::Vector3d& n_I) const {
    const Eigen::Vector3d down_in_plane = n_I - n_I.dot(axle_I) * axle_I;
    const double norm = down_in_plane.norm();
    if (norm < 1e-9) return c_I - radius_ * n_I;  // wheel lying flat
    return c_I - radius_ * down_in_plane / norm;
  }

  // Columns: glide (the torso's x projected on the terrain), lateral n × glide, normal n.
  static Eigen::Matrix3d GlideFrame(const Eigen::Matrix3d& R_IB, const Eigen::Vector3d& n_I) {
    Eigen::Vector3d t = R_IB.col(0) - R_IB.col(0).dot(n_I) * n_I;
    if (t.norm() < 1e-9) t = R_IB.col(1).cross(n_I);  // torso pointing along the normal
    t.normalize();
    Eigen::Matrix3d R_IT;
    R_IT.col(0) = t;
    R_IT.col(1) = n_I.cross(t);
    R_IT.col(2) = n_I;
    return R_IT;
  }

  SkateGeometry geometry_;
  std::array<Eigen::Vector3d, 2> p_FA_F_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double radius_{0.0};
  Eigen::Vector3d p_FK_F_{Eigen::Vector3d::Zero()};  // centre of the claw tip
  double claw_radius_{0.0};
  double mu_lateral_{0.0};
  double mu_push_{0.0};
  double f_normal_min_{0.0};
  double f_normal_max_{0.0};
  double blend_{0.02};
};

}  // namespace inline_skate

// The library's manifest: the loader finds the class by the name given here.
SKATE_PLUGIN_LIBRARY("inline_skate",
                     SKATE_PLUGIN_CLASS(inline_skate::InlineSkate, "inline::InlineSkate"))
