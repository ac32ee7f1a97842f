#pragma once
// The triangle meshes a URDF's <mesh filename="..." scale="..."/> references, for the replay
// page: STL (binary and ASCII) and COLLADA (.dae: <triangles>, <polylist> and <polygons> of
// its <library_geometries>, placed by its <visual_scene>'s node transforms — <matrix>,
// <translate>, <rotate>, <scale> — in metres (<unit meter>) and z up (<up_axis>)).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace skate::view {

struct TriangleMesh {
  std::vector<float> positions;  // 9 per triangle (three vertices' x y z), m, in the mesh frame
  std::size_t triangles() const { return positions.size() / 9; }
};

// Where a URDF mesh filename points: package://NAME/REST is REST under a folder NAME found
// above the URDF's folder, or under ROS_PACKAGE_PATH's folders (NAME/REST) or
// AMENT_PREFIX_PATH's (share/NAME/REST); file://PATH and absolute paths as they are; a relative
// path against the URDF's folder. "" when no such file exists.
std::string ResolveMeshPath(const std::string& filename, const std::string& urdf_file);

// The mesh in `path` (by its extension, case-insensitive: .stl or .dae), every vertex scaled by
// `scale`. Throws std::runtime_error naming the file and what is wrong.
TriangleMesh LoadMesh(const std::string& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace skate::view
