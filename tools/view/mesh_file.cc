#include "mesh_file.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace skate::view {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxTriangles = 2000000;  // beyond this a page would not load anyway

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<std::string> SplitPath(const char* value) {
  std::vector<std::string> out;
  if (value == nullptr) return out;
  std::stringstream in(value);
  std::string item;
  while (std::getline(in, item, ':')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 const Eigen::Vector3d& scale, const std::string& path, TriangleMesh* mesh) {
  if (mesh->triangles() >= kMaxTriangles) {
    Fail(path, "more than " + std::to_string(kMaxTriangles) + " triangles");
  }
  for (const Eigen::Vector3d* v : {&a, &b, &c}) {
    const Eigen::Vector3d s = v->cwiseProduct(scale);
    if (!s.allFinite()) Fail(path, "a vertex is not finite");
    for (int i = 0; i < 3; ++i) mesh->positions.push_back(static_cast<float>(s[i]));
  }
}

// ---- STL -------------------------------------------------------------------------------

TriangleMesh LoadStl(const std::string& path, const Eigen::Vector3d& scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot be read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh mesh;
  // Binary: an 80-byte header, a uint32 count, 50 bytes a triangle. An ASCII file starts with
  // "solid", but so do some binary ones: the size decides.
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(count)) {
      for (std::uint32_t t = 0; t < count; ++t) {
        const char* r = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip normal
        Eigen::Vector3d v[3];
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, r + 12 * k, 12);
          v[k] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
        }
        AddTriangle(v[0], v[1], v[2], scale, path, &mesh);
      }
      return mesh;
    }
  }
  if (bytes.compare(0, 5, "solid") != 0) {
    Fail(path, "neither a binary STL (84 + 50 n bytes) nor an ASCII one (\"solid ...\")");
  }
  std::istringstream text(bytes);
  std::string word;
  std::vector<Eigen::Vector3d> facet;
  while (text >> word) {
    if (word == "vertex") {
      Eigen::Vector3d v;
      if (!(text >> v.x() >> v.y() >> v.z())) Fail(path, "a vertex without three numbers");
      facet.push_back(v);
    } else if (word == "endfacet") {
      if (facet.size() != 3) Fail(path, "a facet without three vertices");
      AddTriangle(facet[0], facet[1], facet[2], scale, path, &mesh);
      facet.clear();
    }
  }
  if (mesh.triangles() == 0) Fail(path, "an ASCII STL without facets");
  return mesh;
}

// ---- COLLADA ---------------------------------------------------------------------------

std::vector<double> Numbers(const char* text) {
  std::vector<double> out;
  if (text == nullptr) return out;
  const char* p = text;
  char* end = nullptr;
  for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
    out.push_back(v);
    p = end;
  }
  return out;
}

const tinyxml2::XMLElement* Child(const tinyxml2::XMLElement* e, const char* name) {
  return e ? e->FirstChildElement(name) : nullptr;
}

std::string Id(const char* url) {  // "#name" -> "name"
  if (url == nullptr) return "";
  return url[0] == '#' ? std::string(url + 1) : std::string(url);
}

class Collada {
 public:
  Collada(const std::string& path, const Eigen::Vector3d& scale) : path_(path), scale_(scale) {
    if (doc_.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
      Fail(path, std::string("not a readable COLLADA file: ") + doc_.ErrorStr());
    }
    root_ = doc_.FirstChildElement("COLLADA");
    if (!root_) Fail(path, "no <COLLADA> root element");
    const tinyxml2::XMLElement* asset = Child(root_, "asset");
    if (const tinyxml2::XMLElement* unit = Child(asset, "unit")) {
      unit_ = unit->DoubleAttribute("meter", 1.0);
    }
    if (const tinyxml2::XMLElement* up = Child(asset, "up_axis"); up && up->GetText()) {
      up_axis_ = up->GetText();
    }
    for (const tinyxml2::XMLElement* g = Child(Child(root_, "library_geometries"), "geometry"); g;
         g = g->NextSiblingElement("geometry")) {
      if (g->Attribute("id")) geometries_[g->Attribute("id")] = g;
    }
    for (const tinyxml2::XMLElement* n = Child(Child(root_, "library_nodes"), "node"); n;
         n = n->NextSiblingElement("node")) {
      if (n->Attribute("id")) nodes_[n->Attribute("id")] = n;
    }
  }

  TriangleMesh Load() {
    // Z up, metres: the unit and a Y_UP or X_UP file's axes turned onto the URDF's.
    Eigen::Matrix4d up = Eigen::Matrix4d::Identity();
    if (up_axis_ == "Y_UP") {
      up.topLeftCorner<3, 3>() =
          Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    } else if (up_axis_ == "X_UP") {
      up.topLeftCorner<3, 3>() =
          Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }
    Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
    root.topLeftCorner<3, 3>() *= unit_;
    root = up * root;
    const tinyxml2::XMLElement* scene = nullptr;
    if (const tinyxml2::XMLElement* s = Child(Child(root_, "scene"), "instance_visual_scene")) {
      const std::string id = Id(s->Attribute("url"));
      for (const tinyxml2::XMLElement* v =
               Child(Child(root_, "library_visual_scenes"), "visual_scene");
           v; v = v->NextSiblingElement("visual_scene")) {
        if (v->Attribute("id") && id == v->Attribute("id")) scene = v;
      }
    }
    if (!scene) scene = Child(Child(root_, "library_visual_scenes"), "visual_scene");
    if (scene) {
      for (const tinyxml2::XMLElement* n = Child(scene, "node"); n;
           n = n->NextSiblingElement("node")) {
        Node(n, root, 0);
      }
    } else {  // no scene: every geometry as it is
      for (const auto& [id, g] : geometries_) Geometry(g, root);
    }
    if (mesh_.triangles() == 0) Fail(path_, "no triangles in its geometries");
    return std::move(mesh_);
  }

 private:
  Eigen::Matrix4d NodeTransform(const tinyxml2::XMLElement* node) const {
    Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
    for (const tinyxml2::XMLElement* t = node->FirstChildElement(); t;
         t = t->NextSiblingElement()) {
      const std::string name = t->Name();
      const std::vector<double> v = Numbers(t->GetText());
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      if (name == "matrix" && v.size() == 16) {
        T = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(v.data());
      } else if (name == "translate" && v.size() == 3) {
        T.topRightCorner<3, 1>() = Eigen::Vector3d(v[0], v[1], v[2]);
      } else if (name == "rotate" && v.size() == 4) {
        const Eigen::Vector3d axis(v[0], v[1], v[2]);
        if (axis.norm() > 0) {
          T.topLeftCorner<3, 3>() =
              Eigen::AngleAxisd(v[3] * kPi / 180.0, axis.normalized()).toRotationMatrix();
        }
      } else if (name == "scale" && v.size() == 3) {
        T.topLeftCorner<3, 3>() = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
      } else {
        continue;
      }
      X = X * T;
    }
    return X;
  }

  void Node(const tinyxml2::XMLElement* node, const Eigen::Matrix4d& parent, int depth) {
    if (depth > 64) Fail(path_, "nodes nested deeper than 64 (a cycle of <instance_node>?)");
    const Eigen::Matrix4d X = parent * NodeTransform(node);
    for (const tinyxml2::XMLElement* g = node->FirstChildElement("instance_geometry"); g;
         g = g->NextSiblingElement("instance_geometry")) {
      const auto it = geometries_.find(Id(g->Attribute("url")));
      if (it == geometries_.end()) {
        Fail(path_, "<instance_geometry url=\"" +
                        std::string(g->Attribute("url") ? g->Attribute("url") : "") +
                        "\">: no such geometry");
      }
      Geometry(it->second, X);
    }
    for (const tinyxml2::XMLElement* i = node->FirstChildElement("instance_node"); i;
         i = i->NextSiblingElement("instance_node")) {
      const auto it = nodes_.find(Id(i->Attribute("url")));
      if (it != nodes_.end()) Node(it->second, X, depth + 1);
    }
    for (const tinyxml2::XMLElement* c = node->FirstChildElement("node"); c;
         c = c->NextSiblingElement("node")) {
      Node(c, X, depth + 1);
    }
  }

  // The float_array of <source id=...> (positions, stride 3).
  std::vector<Eigen::Vector3d> Positions(const tinyxml2::XMLElement* mesh, const std::string& id) {
    for (const tinyxml2::XMLElement* s = mesh->FirstChildElement("source"); s;
         s = s->NextSiblingElement("source")) {
      if (!s->Attribute("id") || id != s->Attribute("id")) continue;
      const tinyxml2::XMLElement* array = Child(s, "float_array");
      if (!array) Fail(path_, "<source id=\"" + id + "\">: no <float_array>");
      const std::vector<double> v = Numbers(array->GetText());
      int stride = 3;
      if (const tinyxml2::XMLElement* a = Child(Child(s, "technique_common"), "accessor")) {
        stride = a->IntAttribute("stride", 3);
      }
      if (stride < 3) Fail(path_, "<source id=\"" + id + "\">: positions with stride < 3");
      std::vector<Eigen::Vector3d> out;
      for (std::size_t i = 0; i + 2 < v.size(); i += static_cast<std::size_t>(stride)) {
        out.emplace_back(v[i], v[i + 1], v[i + 2]);
      }
      return out;
    }
    Fail(path_, "no <source id=\"" + id + "\"> for the positions");
  }

  void Geometry(const tinyxml2::XMLElement* geometry, const Eigen::Matrix4d& X) {
    const tinyxml2::XMLElement* mesh = Child(geometry, "mesh");
    if (!mesh) return;  // a spline or convex hull: not drawn
    // <vertices id> names the POSITION source the primitives' VERTEX input points at.
    std::map<std::string, std::string> position_of_vertices;
    for (const tinyxml2::XMLElement* v = mesh->FirstChildElement("vertices"); v;
         v = v->NextSiblingElement("vertices")) {
      for (const tinyxml2::XMLElement* in = v->FirstChildElement("input"); in;
           in = in->NextSiblingElement("input")) {
        if (in->Attribute("semantic", "POSITION") && v->Attribute("id")) {
          position_of_vertices[v->Attribute("id")] = Id(in->Attribute("source"));
        }
      }
    }
    for (const tinyxml2::XMLElement* prim = mesh->FirstChildElement(); prim;
         prim = prim->NextSiblingElement()) {
      const std::string kind = prim->Name();
      if (kind != "triangles" && kind != "polylist" && kind != "polygons") continue;
      int stride = 0, vertex_offset = -1;
      std::string source;
      for (const tinyxml2::XMLElement* in = prim->FirstChildElement("input"); in;
           in = in->NextSiblingElement("input")) {
        const int offset = in->IntAttribute("offset", 0);
        stride = std::max(stride, offset + 1);
        if (in->Attribute("semantic", "VERTEX")) {
          vertex_offset = offset;
          const std::string id = Id(in->Attribute("source"));
          source = position_of_vertices.count(id) ? position_of_vertices[id] : id;
        }
      }
      if (vertex_offset < 0) continue;
      const std::vector<Eigen::Vector3d> positions = Positions(mesh, source);
      auto vertex = [&](const std::vector<double>& p, std::size_t corner) {
        const std::size_t at =
            corner * static_cast<std::size_t>(stride) + static_cast<std::size_t>(vertex_offset);
        const long index = at < p.size() ? static_cast<long>(p[at]) : -1;
        if (index < 0 || static_cast<std::size_t>(index) >= positions.size()) {
          Fail(path_, "<" + kind + ">: a vertex index outside its positions");
        }
        const Eigen::Vector4d h = X * positions[static_cast<std::size_t>(index)].homogeneous();
        return Eigen::Vector3d(h.head<3>());
      };
      // A polygon of n corners (from `first`) as a fan of n - 2 triangles.
      auto fan = [&](const std::vector<double>& p, std::size_t first, std::size_t n) {
        for (std::size_t k = 1; k + 1 < n; ++k) {
          AddTriangle(vertex(p, first), vertex(p, first + k), vertex(p, first + k + 1), scale_,
                      path_, &mesh_);
        }
      };
      if (kind == "triangles") {
        const std::vector<double> p = Numbers(Child(prim, "p") ? Child(prim, "p")->GetText() : "");
        const std::size_t corners = p.size() / static_cast<std::size_t>(stride);
        for (std::size_t c = 0; c + 3 <= corners; c += 3) fan(p, c, 3);
      } else if (kind == "polylist") {
        const std::vector<double> p = Numbers(Child(prim, "p") ? Child(prim, "p")->GetText() : "");
        const std::vector<double> counts =
            Numbers(Child(prim, "vcount") ? Child(prim, "vcount")->GetText() : "");
        std::size_t first = 0;
        for (double n : counts) {
          if (!(n >= 3.0 && n <= 1e6)) Fail(path_, "<polylist>: a <vcount> that is no polygon");
          fan(p, first, static_cast<std::size_t>(n));
          first += static_cast<std::size_t>(n);
        }
      } else {  // <polygons>: one <p> per polygon
        for (const tinyxml2::XMLElement* e = prim->FirstChildElement("p"); e;
             e = e->NextSiblingElement("p")) {
          const std::vector<double> p = Numbers(e->GetText());
          fan(p, 0, p.size() / static_cast<std::size_t>(stride));
        }
      }
    }
  }

  std::string path_;
  Eigen::Vector3d scale_;
  tinyxml2::XMLDocument doc_;
  const tinyxml2::XMLElement* root_{nullptr};
  double unit_{1.0};
  std::string up_axis_{"Y_UP"};  // COLLADA's default
  std::map<std::string, const tinyxml2::XMLElement*> geometries_, nodes_;
  TriangleMesh mesh_;
};

}  // namespace

std::string ResolveMeshPath(const std::string& filename, const std::string& urdf_file) {
  const fs::path urdf_dir = fs::absolute(urdf_file).parent_path();
  const std::string kPackage = "package://", kFile = "file://";
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos) return "";
    const std::string package = rest.substr(0, slash), inside = rest.substr(slash + 1);
    for (fs::path dir = urdf_dir; !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && IsFile(dir / inside)) return (dir / inside).string();
      if (IsFile(dir / package / inside)) return (dir / package / inside).string();
      if (dir == dir.parent_path()) break;
    }
    for (const std::string& d : SplitPath(std::getenv("ROS_PACKAGE_PATH"))) {
      if (IsFile(fs::path(d) / package / inside)) return (fs::path(d) / package / inside).string();
    }
    for (const std::string& d : SplitPath(std::getenv("AMENT_PREFIX_PATH"))) {
      const fs::path p = fs::path(d) / "share" / package / inside;
      if (IsFile(p)) return p.string();
    }
    return "";
  }
  fs::path p =
      filename.rfind(kFile, 0) == 0 ? fs::path(filename.substr(kFile.size())) : fs::path(filename);
  if (p.is_relative()) p = urdf_dir / p;
  return IsFile(p) ? p.lexically_normal().string() : "";
}

TriangleMesh LoadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  const std::string extension = Lower(fs::path(path).extension().string());
  if (extension == ".stl") return LoadStl(path, scale);
  if (extension == ".dae") return Collada(path, scale).Load();
  Fail(path, "a mesh the replay cannot read (expected .stl or .dae)");
}

}  // namespace skate::view
