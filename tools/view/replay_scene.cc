#include "replay_scene.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <set>

#include "float_encoding.h"
#include "mesh_file.h"
#include "skate/config/config_error.h"

namespace skate::view {
namespace {

using evaluation::Json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
// three.js's order: x, y, z, w.
Json Quat(const Eigen::Quaterniond& q) { return Json::array({q.x(), q.y(), q.z(), q.w()}); }

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// One URDF geometry as {kind, size} (a mesh: {kind, triangles (base64 float32, 9 per
// triangle, scaled, in the visual's frame)}); false, with the reason in `*why`, for what the
// page cannot draw.
bool ShapeOf(const urdf::Geometry& g, const std::string& urdf_file, Json* shape, std::string* why) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      (*shape)["kind"] = "box";
      (*shape)["size"] = Json::array({b.dim.x, b.dim.y, b.dim.z});
      return true;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      (*shape)["kind"] = "cylinder";
      (*shape)["size"] = Json::array({c.radius, c.length});
      return true;
    }
    case urdf::Geometry::SPHERE: {
      (*shape)["kind"] = "sphere";
      (*shape)["size"] = Json::array({static_cast<const urdf::Sphere&>(g).radius});
      return true;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const std::string path = ResolveMeshPath(m.filename, urdf_file);
      if (path.empty()) {
        *why = m.filename + ": not found";
        return false;
      }
      try {
        const TriangleMesh mesh = LoadMesh(path, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
        (*shape)["kind"] = "mesh";
        (*shape)["file"] = path;
        (*shape)["triangles"] = Base64Float32(mesh.positions);
      } catch (const std::exception& e) {
        *why = e.what();
        return false;
      }
      return true;
    }
    default:
      *why = "an unknown URDF geometry";
      return false;
  }
}

const char* KindName(SkatePrimitive::Kind kind) {
  switch (kind) {
    case SkatePrimitive::Kind::kWheel:
      return "wheel";
    case SkatePrimitive::Kind::kBlade:
      return "blade";
    case SkatePrimitive::Kind::kClaw:
      return "claw";
    case SkatePrimitive::Kind::kSphere:
      return "sphere";
    case SkatePrimitive::Kind::kMount:
      break;
  }
  return "mount";
}

}  // namespace

SceneExport ExportRobot(const ConfiguredRobot& robot) {
  const RobotModel& model = *robot.model;
  const std::string& file = robot.config.urdf_file;
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(file);
  if (!urdf_model) {
    throw ConfigError(file, 0, "<robot>",
                      "not a valid URDF (urdfdom rejected it; run check_urdf for details)");
  }
  SceneExport out;
  out.bodies = Json::array();
  out.shapes = Json::array();
  out.legs = Json::array();
  for (const RobotBody& body : model.bodies()) out.bodies.push_back({{"link", body.link}});
  // The skates replace the feet's own geometry, as in the simulator.
  std::set<std::string> feet;
  for (const LegConfig& leg : robot.config.legs) feet.insert(leg.foot_frame);
  std::vector<std::shared_ptr<urdf::Link>> links;
  urdf_model->getLinks(links);
  std::sort(links.begin(), links.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const auto& link : links) {
    const int f = model.FrameIndex(link->name);
    if (f < 0 || feet.count(link->name) != 0) continue;
    const RobotFrame& frame = model.frames()[f];
    std::vector<std::pair<urdf::Pose, urdf::GeometrySharedPtr>> geometry;
    for (const urdf::VisualSharedPtr& v : link->visual_array) {
      if (v && v->geometry) geometry.emplace_back(v->origin, v->geometry);
    }
    if (geometry.empty()) {
      for (const urdf::CollisionSharedPtr& c : link->collision_array) {
        if (c && c->geometry) geometry.emplace_back(c->origin, c->geometry);
      }
    }
    for (const auto& [origin, g] : geometry) {
      Json shape = {{"body", frame.body}, {"link", link->name}};
      std::string why;
      if (!ShapeOf(*g, file, &shape, &why)) {
        out.skipped.push_back(link->name + ": " + why);
        continue;
      }
      const Eigen::Isometry3d X_BkC = frame.X_BkF * ToIsometry(origin);
      shape["p"] = Vec(X_BkC.translation());
      shape["q"] = Quat(Eigen::Quaterniond(X_BkC.linear()));
      out.shapes.push_back(shape);
    }
  }
  const SkateGeometry& skate = robot.skate->Geometry();
  const RobotData data = [&] {
    RobotData d = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &d);
    return d;
  }();
  for (const RobotLeg& leg : model.legs()) {
    const double foot_x = model.FramePose(data, leg.foot_frame).translation().x();
    Json shapes = Json::array();
    for (const SkatePrimitive& p : skate.primitives) {
      if (!p.CarriedBy(foot_x)) continue;
      shapes.push_back({{"kind", KindName(p.kind)},
                        {"radius", p.radius},
                        {"width", p.width},
                        {"length", p.length},
                        {"p", Vec(p.X_FP.translation())},
                        {"q", Quat(Eigen::Quaterniond(p.X_FP.linear()))}});
    }
    out.legs.push_back({{"name", leg.name}, {"shapes", shapes}});
  }
  return out;
}

Json ExportWorld(const sim::WorldDescription& world) {
  Json planes = Json::array(), boxes = Json::array(), fields = Json::array();
  for (const sim::PlaneTerrain& p : world.planes) {
    planes.push_back({{"n", Vec(p.n_I)}, {"offset", p.offset}});
  }
  for (const sim::BoxTerrain& b : world.boxes) {
    boxes.push_back({{"p", Vec(b.X_IR.translation())},
                     {"q", Quat(Eigen::Quaterniond(b.X_IR.linear()))},
                     {"size", Vec(b.size)}});
  }
  std::vector<sim::HeightfieldTerrain> heightfields = world.heightfields;
  for (const sim::OctomapTerrain& o : world.octomaps) {
    heightfields.push_back(sim::OctomapToHeightfield(o.file, o.floor, o.line));
  }
  for (const sim::HeightfieldTerrain& h : heightfields) {
    const std::vector<float> heights(h.heights.begin(), h.heights.end());
    fields.push_back({{"origin", Json::array({h.origin.x(), h.origin.y()})},
                      {"spacing", Json::array({h.spacing.x(), h.spacing.y()})},
                      {"columns", h.columns},
                      {"rows", h.rows},
                      {"heights", Base64Float32(heights)}});
  }
  return {{"planes", planes}, {"boxes", boxes}, {"heightfields", fields}};
}

}  // namespace skate::view
