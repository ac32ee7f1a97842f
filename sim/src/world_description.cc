#include "skate/sim/world_description.h"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "skate/config/config_error.h"
#include "skate/config/xml_document.h"

namespace fs = std::filesystem;

// fs::exists throws on a name the OS refuses (too long, say): a config naming such a file gets
// the same clear "does not exist" error as any missing file (found by config_loader_fuzz).
[[maybe_unused]] static bool PathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

namespace skate::sim {

WorldDescription WorldDescription::Flat(double friction) {
  WorldDescription w;
  w.name = "flat";
  PlaneTerrain ground;
  ground.friction = friction;
  w.planes.push_back(ground);
  return w;
}

PlaneTerrain MakeIncline(double angle, double heading, double height, double friction) {
  PlaneTerrain p;
  p.n_I = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
          Eigen::Vector3d(-std::sin(angle), 0.0, std::cos(angle));
  p.offset = p.n_I.z() * height;  // through (0, 0, height)
  p.friction = friction;
  return p;
}

BoxTerrain MakeRamp(double angle, double heading, double length, double width, double thickness,
                    const Eigen::Vector2d& foot_xy, double friction, double foot_height) {
  BoxTerrain b;
  const Eigen::Matrix3d R_IR = (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  const Eigen::Vector3d p_IFoot_I(foot_xy.x(), foot_xy.y(), foot_height);
  // The top face's lower edge is the foot; the slab hangs below its top face.
  const Eigen::Vector3d p_ITop_I = p_IFoot_I + 0.5 * length * R_IR.col(0);
  b.X_IR.linear() = R_IR;
  b.X_IR.translation() = p_ITop_I - 0.5 * thickness * R_IR.col(2);
  b.size = Eigen::Vector3d(length, width, thickness);
  b.friction = friction;
  return b;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<double> ParseNumberText(const std::string& file, const tinyxml2::XMLElement& e,
                                    const std::string& what, const std::string& text) {
  std::vector<double> values;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      xml::Fail(file, e, what + ": expected whitespace-separated numbers, got '" + token + "'");
    }
    values.push_back(v);
  }
  return values;
}

std::vector<double> Numbers(const std::string& file, const tinyxml2::XMLElement& e,
                            const char* attribute, int count) {
  const std::vector<double> v =
      ParseNumberText(file, e, std::string("attribute '") + attribute + "'",
                      xml::RequiredString(file, e, attribute));
  if (count >= 0 && static_cast<int>(v.size()) != count) {
    xml::Fail(file, e,
              std::string("attribute '") + attribute + "': expected " + std::to_string(count) +
                  " numbers, got " + std::to_string(v.size()));
  }
  return v;
}

bool Bool(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute,
          bool default_value) {
  const char* v = e.Attribute(attribute);
  if (v == nullptr) return default_value;
  const std::string s(v);
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  xml::Fail(file, e,
            std::string("attribute '") + attribute + "': expected true or false, got '" + s + "'");
}

int Int(const std::string& file, const tinyxml2::XMLElement& e, const char* attribute, int min,
        int max) {
  const double v = xml::RequiredDouble(file, e, attribute, min, max);
  if (v != std::floor(v)) {
    xml::Fail(file, e, std::string("attribute '") + attribute + "': expected an integer");
  }
  return static_cast<int>(v);
}

double Friction(const std::string& file, const tinyxml2::XMLElement& e) {
  return xml::OptionalDouble(file, e, "friction", kDefaultFloorFriction, 0.0, 10.0);
}

std::string Resolve(const std::string& world_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute() || world_file.empty()) return p.lexically_normal().string();
  return (fs::absolute(world_file).parent_path() / p).lexically_normal().string();
}

// A map file (an OctoMap .bt): beside the world file, else in each folder of SKATE_DATA_PATH
// (colon-separated), else in the data folder of this build or install (<exe>/../data,
// <exe>/../share/skate/data), where the build writes the shipped maps. Every folder tried is
// listed in `searched` when none has it.
std::string FindMapFile(const std::string& world_file, const std::string& path,
                        std::string* searched) {
  const std::string beside = Resolve(world_file, path);
  if (PathExists(beside) || fs::path(path).is_absolute()) return beside;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SKATE_DATA_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':')) {
      if (!d.empty()) dirs.emplace_back(d);
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path().parent_path() / "data");
    dirs.push_back(exe.parent_path().parent_path() / "share" / "skate" / "data");
  }
  *searched = fs::path(beside).parent_path().string();
  for (const fs::path& d : dirs) {
    const fs::path candidate = d / path;
    if (PathExists(candidate)) return candidate.lexically_normal().string();
    *searched += ", " + d.lexically_normal().string();
  }
  return beside;
}

void ReadSolver(const std::string& file, const tinyxml2::XMLElement& e, SolverSettings* s) {
  xml::CheckAttributes(
      file, e, {"iterations", "contact_erp", "joint_erp", "friction_erp", "cfm", "warmstart"});
  xml::CheckChildren(file, e, {});
  if (e.Attribute("iterations") != nullptr) s->iterations = Int(file, e, "iterations", 1, 10000);
  s->contact_erp = xml::OptionalDouble(file, e, "contact_erp", s->contact_erp, 0.0, 1.0);
  s->joint_erp = xml::OptionalDouble(file, e, "joint_erp", s->joint_erp, 0.0, 1.0);
  s->friction_erp = xml::OptionalDouble(file, e, "friction_erp", s->friction_erp, 0.0, 1.0);
  s->cfm = xml::OptionalDouble(file, e, "cfm", s->cfm, 0.0, 1.0);
  s->warmstart = Bool(file, e, "warmstart", s->warmstart);
}

HeightfieldTerrain ReadHeightfield(const std::string& file, const tinyxml2::XMLElement& e) {
  xml::CheckAttributes(file, e,
                       {"origin", "spacing", "columns", "rows", "heights", "file", "friction"});
  xml::CheckChildren(file, e, {});
  HeightfieldTerrain hf;
  hf.line = e.GetLineNum();
  const std::vector<double> origin = Numbers(file, e, "origin", 2);
  hf.origin = Eigen::Vector2d(origin[0], origin[1]);
  const std::vector<double> spacing = Numbers(file, e, "spacing", 2);
  if (spacing[0] <= 0.0 || spacing[1] <= 0.0) {
    xml::Fail(file, e, "attribute 'spacing': expected two positive numbers (m)");
  }
  hf.spacing = Eigen::Vector2d(spacing[0], spacing[1]);
  hf.columns = Int(file, e, "columns", 2, 100000);
  hf.rows = Int(file, e, "rows", 2, 100000);
  hf.friction = Friction(file, e);
  const bool inline_heights = e.Attribute("heights") != nullptr;
  const bool file_heights = e.Attribute("file") != nullptr;
  if (inline_heights == file_heights) {
    xml::Fail(file, e, "expected exactly one of the attributes 'heights' and 'file'");
  }
  if (inline_heights) {
    hf.heights = Numbers(file, e, "heights", -1);
  } else {
    const std::string path = Resolve(file, xml::RequiredString(file, e, "file"));
    std::ifstream in(path);
    if (!in) xml::Fail(file, e, "cannot read the heights file '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    hf.heights = ParseNumberText(file, e, "heights file '" + path + "'", text.str());
  }
  const size_t expected = static_cast<size_t>(hf.columns) * static_cast<size_t>(hf.rows);
  if (hf.heights.size() != expected) {
    xml::Fail(file, e,
              "expected columns x rows = " + std::to_string(expected) + " heights, got " +
                  std::to_string(hf.heights.size()));
  }
  return hf;
}

WorldDescription ParseWorldElement(const std::string& file, const tinyxml2::XMLElement& root) {
  xml::CheckAttributes(file, root, {"name", "format"});
  xml::CheckChildren(file, root,
                     {"gravity", "solver", "ground", "incline", "ramp", "heightfield", "octomap"});
  WorldDescription w;
  w.file = file.empty() ? file : fs::absolute(file).lexically_normal().string();
  w.name = xml::RequiredString(file, root, "name");
  if (xml::RequiredString(file, root, "format") != "1") {
    xml::Fail(file, root, "attribute 'format': this simulator reads world format 1");
  }
  if (const tinyxml2::XMLElement* g = xml::Child(file, root, "gravity", false)) {
    xml::CheckAttributes(file, *g, {"value"});
    xml::CheckChildren(file, *g, {});
    const std::vector<double> v = Numbers(file, *g, "value", 3);
    w.g_I = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (const tinyxml2::XMLElement* s = xml::Child(file, root, "solver", false)) {
    ReadSolver(file, *s, &w.solver);
  }
  int terrain_count = 0;
  for (const tinyxml2::XMLElement* e = root.FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "gravity" || name == "solver") continue;
    ++terrain_count;
    xml::CheckChildren(file, *e, {});
    if (name == "ground") {
      xml::CheckAttributes(file, *e, {"height", "friction"});
      PlaneTerrain p;
      p.offset = xml::OptionalDouble(file, *e, "height", 0.0, -1e4, 1e4);
      p.friction = Friction(file, *e);
      p.line = e->GetLineNum();
      w.planes.push_back(p);
    } else if (name == "incline") {
      xml::CheckAttributes(file, *e, {"angle_deg", "heading_deg", "height", "friction"});
      PlaneTerrain p =
          MakeIncline(xml::RequiredDouble(file, *e, "angle_deg", -80.0, 80.0) * kDeg,
                      xml::OptionalDouble(file, *e, "heading_deg", 0.0, -360, 360) * kDeg,
                      xml::OptionalDouble(file, *e, "height", 0.0, -1e4, 1e4), Friction(file, *e));
      p.line = e->GetLineNum();
      w.planes.push_back(p);
    } else if (name == "ramp") {
      xml::CheckAttributes(file, *e,
                           {"angle_deg", "length", "width", "thickness", "foot", "foot_height",
                            "heading_deg", "friction"});
      const std::vector<double> foot = Numbers(file, *e, "foot", 2);
      BoxTerrain b = MakeRamp(xml::RequiredDouble(file, *e, "angle_deg", 0.0, 80.0) * kDeg,
                              xml::OptionalDouble(file, *e, "heading_deg", 0.0, -360, 360) * kDeg,
                              xml::RequiredDouble(file, *e, "length", 1e-3, 1e4),
                              xml::RequiredDouble(file, *e, "width", 1e-3, 1e4),
                              xml::OptionalDouble(file, *e, "thickness", 0.2, 1e-3, 100.0),
                              Eigen::Vector2d(foot[0], foot[1]), Friction(file, *e),
                              xml::OptionalDouble(file, *e, "foot_height", 0.0, -1e4, 1e4));
      b.line = e->GetLineNum();
      w.boxes.push_back(b);
    } else if (name == "heightfield") {
      w.heightfields.push_back(ReadHeightfield(file, *e));
    } else if (name == "octomap") {
      xml::CheckAttributes(file, *e, {"file", "mode", "floor", "friction"});
      OctomapTerrain o;
      o.line = e->GetLineNum();
      std::string searched;
      o.file = FindMapFile(file, xml::RequiredString(file, *e, "file"), &searched);
      const std::string mode = xml::OptionalString(*e, "mode", "heightfield");
      if (mode == "heightfield") {
        o.mode = OctomapTerrain::Mode::kHeightfield;
      } else if (mode == "boxes") {
        o.mode = OctomapTerrain::Mode::kBoxes;
      } else if (mode == "columns") {
        o.mode = OctomapTerrain::Mode::kColumns;
      } else {
        xml::Fail(file, *e,
                  "attribute 'mode': expected heightfield, columns or boxes, got '" + mode + "'");
      }
      if (e->Attribute("floor") != nullptr)
        o.floor = xml::RequiredDouble(file, *e, "floor", -1e4, 1e4);
      o.friction = Friction(file, *e);
      if (!PathExists(o.file)) {
        const std::string given = xml::RequiredString(file, *e, "file");
        xml::Fail(file, *e,
                  searched.empty() ? "OctoMap file '" + o.file + "' does not exist"
                                   : "OctoMap file '" + given + "' not found in " + searched +
                                         " (the build writes the shipped maps to <build>/data; "
                                         "SKATE_DATA_PATH adds folders)");
      }
      w.octomaps.push_back(o);
    }
  }
  if (terrain_count == 0) {
    xml::Fail(file, root,
              "expected at least one terrain element (ground, incline, ramp, heightfield, "
              "octomap)");
  }
  return w;
}

}  // namespace

WorldDescription LoadWorld(const std::string& path) {
  const XmlDocument doc = XmlDocument::Load(path);
  return ParseWorldElement(path, doc.Root("skate_world"));
}

WorldDescription ParseWorld(const std::string& text, const std::string& file_name) {
  const XmlDocument doc = XmlDocument::Parse(text, file_name);
  return ParseWorldElement(file_name, doc.Root("skate_world"));
}

}  // namespace skate::sim
