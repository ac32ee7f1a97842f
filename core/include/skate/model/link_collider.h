#pragma once
// The URDF's collision primitives of a robot's links, posed in the robot model's bodies: what
// the simulator builds its link colliders from and what `skate check` finds the lowest point
// of (a torso or knee that would touch the ground at the nominal stance).

#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/export.h"
#include "skate/model/robot_model.h"

namespace skate {

struct LinkCollider {
  enum class Kind { kBox, kCylinder, kSphere };
  std::string link;  // URDF link name
  Kind kind{Kind::kSphere};
  int body{0};                                             // model body index
  Eigen::Isometry3d X_BkL{Eigen::Isometry3d::Identity()};  // the link's frame L in the body
  Eigen::Isometry3d X_LC{Eigen::Isometry3d::Identity()};   // the shape's frame C in L
  // Box: half sizes along C's axes; cylinder (along C's z): radius, radius, half length;
  // sphere: the radius thrice. m.
  Eigen::Vector3d half_extents{Eigen::Vector3d::Zero()};

  Eigen::Isometry3d X_BkC() const { return X_BkL * X_LC; }
  // The lowest z in I of the shape for the body pose X_IBk.
  double LowestZ(const Eigen::Isometry3d& X_IBk) const;
};

// Every <collision> of every URDF link the model knows, links sorted by name (a stable order),
// except `skip_links` (the feet: a skate replaces their collision). Throws ConfigError naming
// the file, the link's line and the geometry for anything but box, cylinder and sphere.
SKATE_API std::vector<LinkCollider> LoadLinkColliders(const std::string& urdf_file,
                                                      const RobotModel& model,
                                                      const std::set<std::string>& skip_links);

}  // namespace skate
