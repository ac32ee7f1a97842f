#pragma once
// Skate model plugin: what touches the ground at the end of a leg. One model serves both sides:
// the controller asks it for the contact point, the glide direction and the QP constraint rows;
// the simulator asks it for a Bullet-free geometry description and builds colliders from it.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

// One rigid primitive of a skate, posed in the foot frame F.
struct SkatePrimitive {
  enum class Kind {
    kWheel,   // cylinder about its local y axis, on a passive (unactuated) axle
    kBlade,   // ice blade: an arc of radius `radius` in its local x-z plane, long along x
    kClaw,    // push claw, rigid with the foot; touches ground only when the leg is moved back
    kSphere,  // point foot
    kMount,   // the skate's frame: rigid mass on the foot, no collider
  };
  Kind kind{Kind::kSphere};
  std::string name;
  Eigen::Isometry3d X_FP{Eigen::Isometry3d::Identity()};  // pose of the primitive in F
  double radius{0.0};                              // m: wheel, blade arc, claw tip or sphere radius
  double width{0.0};                               // m: wheel width, blade thickness
  double length{0.0};                              // m: blade length
  double mass{0.0};                                // kg
  Eigen::Vector3d I_P_P{Eigen::Vector3d::Zero()};  // principal inertia about P's axes, kg·m²
  double friction{0.8};                            // Coulomb coefficient
  // Friction scaling along P's x, y, z (a blade glides along x): (1,1,1) = isotropic.
  Eigen::Vector3d anisotropic_friction{Eigen::Vector3d::Ones()};
  double rolling_resistance{0.0};  // wheel rolling-resistance coefficient c_rr (force/normal)
  // Which legs carry it: 0 every leg, +1 only the front legs (nominal foot x > 0 in B), -1 only
  // the hind legs. A claw at the toe of the hind skates and at the heel of the front ones is
  // the mirror image the two skating directions need.
  int end{0};
  // A wheel whose axle carries the leg's wheel encoder (when the robot config declares
  // <wheel_encoders>), on which legs: none, every leg, or only the left (nominal foot y > 0 in
  // B) or the right ones — the inner wheel of a pair side by side is the left one on the right
  // legs. A skate with no marks has its encoder on a leg's only wheel; once any wheel is marked,
  // the marks say which legs have one, at most one wheel per leg (SkateGeometry::EncoderWheel).
  enum class Encoder { kNone, kEveryLeg, kLeftLegs, kRightLegs };
  Encoder encoder{Encoder::kNone};
  // A wheel lock (a reconfigurable skate; the design's one exception to its physics contract):
  // a brake on the axle that only resists the wheel's rotation, never drives it, holding at
  // most `lock_torque` (N·m; 0: no lock). Its holding torque rises linearly to that bound over
  // `lock_engage_time` (s) once asked to lock, and falls as fast once asked to let go.
  double lock_torque{0.0};
  double lock_engage_time{0.0};

  // Whether the leg whose nominal foot is at x = foot_x_B in B carries it (see `end`).
  bool CarriedBy(double foot_x_B) const { return end == 0 || end == (foot_x_B > 0.0 ? 1 : -1); }
  // Whether it carries the encoder of the leg whose nominal foot is at y = foot_y_B in B.
  bool CarriesEncoderOf(double foot_y_B) const {
    return encoder == Encoder::kEveryLeg || (encoder == Encoder::kLeftLegs && foot_y_B > 0.0) ||
           (encoder == Encoder::kRightLegs && foot_y_B <= 0.0);
  }

  // The lowest z in I of the primitive's surface for the pose X_IP of P (a wheel or blade: its
  // circle about P's y axis; a claw or sphere: its sphere; a mount: its origin).
  double LowestZ(const Eigen::Isometry3d& X_IP) const;
};

struct SkateGeometry {
  std::string model_name;
  std::vector<SkatePrimitive> primitives;
  double TotalMass() const;
  // The index in `primitives` of the wheel carrying the encoder of the leg whose nominal foot is
  // at p_BF_B (B: torso frame, m): the wheel marked for it, or with no marks on the skate its
  // only wheel; -1 when it has none. Throws std::invalid_argument naming the leg `leg_name`
  // when it carries several wheels and none is marked on the skate, or when two are marked for
  // it (configure time).
  int EncoderWheel(const Eigen::Vector3d& p_BF_B, const std::string& leg_name) const;
};

// The terrain-aligned frame T at a contact: x glide direction, y lateral, z terrain normal.
struct ContactFrame {
  Eigen::Vector3d p_IWi_I{Eigen::Vector3d::Zero()};   // contact point
  Eigen::Matrix3d R_IT{Eigen::Matrix3d::Identity()};  // columns: glide, lateral, normal in I
};

class SKATE_API SkateModel : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::SkateModel";
  // 2: SkatePrimitive::encoder (a plugin built against 1 lays SkatePrimitive out differently).
  // 3: SkatePrimitive::lock_torque, lock_engage_time (a wheel lock).
  static constexpr unsigned kInterfaceVersion = 3;
  ~SkateModel() override;

  // Bullet-free description for the simulator (configure-time; may allocate).
  virtual const SkateGeometry& Geometry() const = 0;

  // The contact point for foot pose X_IF (lowest point of the rolling/gliding shape along the
  // terrain normal) and the contact frame, whose x is the torso's forward axis x_B projected on
  // the terrain. Real-time safe.
  virtual ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d& R_IB,
                                      const TerrainPlane& terrain, LegPhase phase) const = 0;

  // Linear constraints on this leg's contact force λ (expressed in C) for a phase.
  // R_CT is the contact frame in C. Real-time safe.
  virtual void ComputeConstraintRows(LegPhase phase, const Eigen::Matrix3d& R_CT,
                                     ContactConstraintRows* rows) const = 0;

  // True when the skate cannot transmit force along its glide direction in `phase`.
  virtual bool GlidesIn(LegPhase phase) const = 0;

  // Whether the skate can be locked to stand like a foot (a wheel lock:
  // SkatePrimitive::lock_torque > 0). Configure-time.
  virtual bool CanLock() const { return false; }
  // The rows of a leg standing on its locked skate: a friction pyramid in place of the
  // rolling's friction triangle, the force along the glide at most what the locks hold at the
  // rim. Only called when CanLock(); by default the stance rows. Real-time safe.
  virtual void ComputeLockedConstraintRows(const Eigen::Matrix3d& R_CT,
                                           ContactConstraintRows* rows) const {
    ComputeConstraintRows(LegPhase::kStance, R_CT, rows);
  }
};

}  // namespace skate
