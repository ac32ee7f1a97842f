// The replay page's mesh reader (tools/view/mesh_file.h): STL (binary, ASCII), COLLADA (units,
// up axis, node transforms, shared-index inputs, polygons), package:// resolution, and errors
// that name the file.

#include "mesh_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace skate::view {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class MeshFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skate_mesh_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  Eigen::Vector3d Vertex(const TriangleMesh& m, std::size_t i) {
    return Eigen::Vector3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
  }
  fs::path dir_;
};

TEST_F(MeshFileTest, AsciiStlScaled) {
  const std::string path = Write("a.STL", R"(solid two
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1000 0 0
  vertex 0 1000 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 1000 0 0
  vertex 1000 1000 0
  vertex 0 1000 0
 endloop
endfacet
endsolid two
)");
  const TriangleMesh m = LoadMesh(path, Eigen::Vector3d::Constant(0.001));
  ASSERT_EQ(m.triangles(), 2u);
  EXPECT_TRUE(Vertex(m, 1).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(Vertex(m, 4).isApprox(Eigen::Vector3d(1, 1, 0)));
}

TEST_F(MeshFileTest, BinaryStlEvenWhenItsHeaderSaysSolid) {
  std::string bytes = "solid but binary";
  bytes.resize(80, '\0');
  const std::uint32_t count = 1;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  const float t[12] = {0, 0, 1, 0.1f, 0.2f, 0.3f, 1, 0, 0, 0, 1, 0};  // normal, three vertices
  bytes.append(reinterpret_cast<const char*>(t), sizeof t);
  bytes.append(2, '\0');
  const TriangleMesh m = LoadMesh(Write("b.stl", bytes), Eigen::Vector3d(2, 2, 2));
  ASSERT_EQ(m.triangles(), 1u);
  EXPECT_TRUE(Vertex(m, 0).isApprox(Eigen::Vector3d(0.2, 0.4, 0.6), 1e-6));
}

TEST_F(MeshFileTest, ColladaUnitsUpAxisNodesAndSharedIndices) {
  // A Y-up file in centimetres: one triangle through <triangles> with a second input (normals,
  // offset 1) and one quad through <polylist>, under a node translated by 100 cm along x.
  const std::string path = Write("m.dae", R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="pos"><float_array id="pa" count="12">0 0 0  10 0 0  10 20 0  0 20 0</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
    <source id="nrm"><float_array id="na" count="3">0 0 1</float_array></source>
    <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="1">
      <input semantic="VERTEX" source="#v" offset="0"/><input semantic="NORMAL" source="#nrm" offset="1"/>
      <p>0 0 1 0 2 0</p>
    </triangles>
    <polylist count="1"><input semantic="VERTEX" source="#v" offset="0"/>
      <vcount>4</vcount><p>0 1 2 3</p></polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><translate>100 0 0</translate><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
  const TriangleMesh m = LoadMesh(path);
  ASSERT_EQ(m.triangles(), 3u);  // 1 + the quad's 2
  // (10, 20, 0) cm, Y up, +100 cm in x: (1.1, 0, 0.2) m, z up.
  EXPECT_TRUE(Vertex(m, 2).isApprox(Eigen::Vector3d(1.1, 0.0, 0.2), 1e-6)) << Vertex(m, 2);
  EXPECT_TRUE(Vertex(m, 0).isApprox(Eigen::Vector3d(1.0, 0.0, 0.0), 1e-6)) << Vertex(m, 0);
}

TEST_F(MeshFileTest, ErrorsNameTheFile) {
  auto error = [](const std::string& path) {
    try {
      LoadMesh(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string junk = Write("junk.stl", "hello");
  EXPECT_THAT(error(junk), HasSubstr(junk + ": neither a binary STL"));
  const std::string obj = Write("x.obj", "v 0 0 0");
  EXPECT_THAT(error(obj),
              HasSubstr(obj + ": a mesh the replay cannot read (expected .stl or .dae)"));
  const std::string bad_index =
      Write("i.dae", R"(<COLLADA><library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array>0 0 0 1 0 0 0 1 0</float_array></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 7</p></triangles>
  </mesh></geometry></library_geometries></COLLADA>)");
  EXPECT_THAT(error(bad_index), HasSubstr(bad_index + ": <triangles>: a vertex index outside"));
  EXPECT_THAT(error((dir_ / "missing.stl").string()), HasSubstr("missing.stl: cannot be read"));
}

TEST_F(MeshFileTest, ResolvesPackageFileAndRelativePaths) {
  const std::string mesh = Write("pkg/meshes/a.stl", "solid");
  const std::string urdf = Write("pkg/urdf/robot.urdf", "<robot/>");
  EXPECT_EQ(ResolveMeshPath("package://pkg/meshes/a.stl", urdf), mesh);
  EXPECT_EQ(fs::path(ResolveMeshPath("../meshes/a.stl", urdf)), fs::path(mesh));
  EXPECT_EQ(ResolveMeshPath("file://" + mesh, urdf), mesh);
  EXPECT_EQ(ResolveMeshPath("package://other/meshes/a.stl", urdf), "");
  // A package elsewhere, on ROS_PACKAGE_PATH.
  const std::string other = Write("ws/other/meshes/b.stl", "solid");
  ::setenv("ROS_PACKAGE_PATH", (dir_ / "ws").c_str(), 1);
  EXPECT_EQ(ResolveMeshPath("package://other/meshes/b.stl", urdf), other);
  ::unsetenv("ROS_PACKAGE_PATH");
}

}  // namespace
}  // namespace skate::view
