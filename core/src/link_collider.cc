#include "skate/model/link_collider.h"

#include <urdf_parser/urdf_parser.h>

#include <tinyxml2.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "skate/config/config_error.h"
#include "urdf_pose.h"

namespace skate {

double LinkCollider::LowestZ(const Eigen::Isometry3d& X_IBk) const {
  const Eigen::Isometry3d X_IC = X_IBk * X_BkC();
  const double z = X_IC.translation().z();
  const Eigen::Matrix3d& R = X_IC.linear();
  switch (kind) {
    case Kind::kBox:
      return z - R.row(2).cwiseAbs().dot(half_extents);
    case Kind::kCylinder: {
      const double a_z = R(2, 2);  // the axis' vertical component
      return z - half_extents.z() * std::abs(a_z) -
             half_extents.x() * std::sqrt(std::max(0.0, 1.0 - a_z * a_z));
    }
    case Kind::kSphere:
      break;
  }
  return z - half_extents.x();
}

namespace {

std::map<std::string, int> LinkLines(const std::string& file) {
  std::map<std::string, int> lines;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) return lines;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (const tinyxml2::XMLElement* e = robot ? robot->FirstChildElement("link") : nullptr;
       e != nullptr; e = e->NextSiblingElement("link")) {
    if (const char* name = e->Attribute("name")) lines[name] = e->GetLineNum();
  }
  return lines;
}

}  // namespace

std::vector<LinkCollider> LoadLinkColliders(const std::string& file, const RobotModel& model,
                                            const std::set<std::string>& skip_links) {
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(file);
  if (!urdf_model) {
    throw ConfigError(file, 0, "<robot>",
                      "not a valid URDF (urdfdom rejected it; run check_urdf for details)");
  }
  std::vector<std::shared_ptr<urdf::Link>> links;
  urdf_model->getLinks(links);
  // By name: the order must not depend on urdfdom's map order.
  std::sort(links.begin(), links.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  std::map<std::string, int> lines;
  std::vector<LinkCollider> out;
  for (const auto& l : links) {
    if (skip_links.count(l->name) != 0) continue;
    const int f = model.FrameIndex(l->name);
    if (f < 0) continue;
    const RobotFrame& frame = model.frames()[f];
    for (const urdf::CollisionSharedPtr& col : l->collision_array) {
      if (!col || !col->geometry) continue;
      LinkCollider c;
      c.link = l->name;
      c.body = frame.body;
      c.X_BkL = frame.X_BkF;
      c.X_LC = internal::ToIsometry(col->origin);
      const urdf::Geometry& g = *col->geometry;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(g);
          c.kind = LinkCollider::Kind::kBox;
          c.half_extents = Eigen::Vector3d(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(g);
          c.kind = LinkCollider::Kind::kCylinder;
          c.half_extents = Eigen::Vector3d(cy.radius, cy.radius, cy.length / 2);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(g);
          c.kind = LinkCollider::Kind::kSphere;
          c.half_extents.setConstant(s.radius);
          break;
        }
        default: {
          if (lines.empty()) lines = LinkLines(file);
          const auto it = lines.find(l->name);
          throw ConfigError(file, it == lines.end() ? 0 : it->second,
                            "<link name=\"" + l->name + "\">",
                            "unsupported collision geometry: the simulator takes box, cylinder "
                            "and sphere primitives (no meshes)");
        }
      }
      if (!c.half_extents.allFinite() || (c.half_extents.array() <= 0.0).any()) {
        throw ConfigError(file, 0, "<link name=\"" + l->name + "\">",
                          "<collision>: expected positive, finite sizes");
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace skate
