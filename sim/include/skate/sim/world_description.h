#pragma once
// The simulated world, read from a world XML file (format 1). Strict: every error is a
// skate::ConfigError naming file:line and the element; unknown elements and attributes are
// errors. Angles in the file are in degrees (suffix _deg), everything else SI.
//
//   <skate_world name="flat" format="1">
//     <gravity value="0 0 -9.81"/>                                   optional
//     <solver iterations="50" contact_erp="0.2" joint_erp="0.2"
//             friction_erp="0.2" cfm="0" warmstart="true"/>          optional
//     <ground height="0" friction="0.8"/>                            infinite plane
//     <incline angle_deg="10" heading_deg="0" height="0" friction="0.8"/>
//         infinite plane through (0, 0, height) rising along the heading
//     <ramp angle_deg="10" length="2" width="3" thickness="0.2" foot="1 0"
//           foot_height="0" heading_deg="0" friction="0.8"/>
//         finite slab whose lower edge (the foot, at z = foot_height) runs out onto the flat;
//         it rises along the heading. Use it together with <ground>. angle_deg 0 with a
//         foot_height makes a raised platform.
//     <heightfield origin="-2 -2" spacing="0.1 0.1" columns="41" rows="41"
//                  heights="..." | file="bumps.txt" friction="0.8"/>
//         heights row by row (rows along y, columns along x), z of each grid point
//     <octomap file="terrain.bt" mode="heightfield" floor="-0.1" friction="0.8"/>
//         occupied voxels of an OctoMap .bt; mode heightfield (2.5D: the top of the highest
//         occupied voxel in each column), columns (the same 2.5D surface as boxes, one per
//         rectangle of equal height: edges only where the ground steps; best for small wheels)
//         or boxes (one box per voxel)
//   </skate_world>
//
// Relative file names resolve against the world file's directory; an OctoMap not found there
// is looked for in each folder of SKATE_DATA_PATH, then in <exe>/../data (the build tree, where
// the build writes the shipped maps) and <exe>/../share/skate/data (an install). Any number of
// terrain elements may be combined. Frozen defaults (regression worlds use them): floor μ 0.8, g
// = 9.81 m/s², 50 solver iterations.

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skate::sim {

inline constexpr double kDefaultFloorFriction = 0.8;

struct SolverSettings {
  int iterations{50};
  double contact_erp{0.2};   // Baumgarte factor of multibody contacts (Bullet m_erp2)
  double joint_erp{0.2};     // joint limits (Bullet m_erp)
  double friction_erp{0.2};  // Bullet m_frictionERP
  double cfm{0.0};           // global constraint force mixing
  bool warmstart{true};
};

// A static infinite plane n·p = offset.
struct PlaneTerrain {
  Eigen::Vector3d n_I{Eigen::Vector3d::UnitZ()};
  double offset{0.0};
  double friction{kDefaultFloorFriction};
  int line{0};
};

// A static box (the finite ramp). X_IR: pose of the box centre R in I.
struct BoxTerrain {
  Eigen::Isometry3d X_IR{Eigen::Isometry3d::Identity()};
  Eigen::Vector3d size{Eigen::Vector3d::Ones()};  // full edge lengths along R's axes
  double friction{kDefaultFloorFriction};
  int line{0};
};

// A grid of heights: z of the point (origin.x + i dx, origin.y + j dy) is heights[j * columns + i].
struct HeightfieldTerrain {
  Eigen::Vector2d origin{Eigen::Vector2d::Zero()};
  Eigen::Vector2d spacing{0.1, 0.1};
  int columns{0};  // along x
  int rows{0};     // along y
  std::vector<double> heights;
  double friction{kDefaultFloorFriction};
  int line{0};
  double MinHeight() const;
  double MaxHeight() const;
};

struct OctomapTerrain {
  enum class Mode { kHeightfield, kColumns, kBoxes };
  std::string file;  // absolute
  Mode mode{Mode::kHeightfield};
  // Height of columns with no occupied voxel; NaN = the bottom of the lowest occupied voxel.
  double floor{std::numeric_limits<double>::quiet_NaN()};
  double friction{kDefaultFloorFriction};
  int line{0};
};

struct WorldDescription {
  std::string file;  // where it was read from ("" when built in code)
  std::string name;
  Eigen::Vector3d g_I{0.0, 0.0, -9.81};
  SolverSettings solver;
  std::vector<PlaneTerrain> planes;
  std::vector<BoxTerrain> boxes;
  std::vector<HeightfieldTerrain> heightfields;
  std::vector<OctomapTerrain> octomaps;

  // Flat ground at z = 0 with friction μ: the regression default.
  static WorldDescription Flat(double friction = kDefaultFloorFriction);
};

// Throw skate::ConfigError (file:line, element, expected) for every problem.
WorldDescription LoadWorld(const std::string& path);
WorldDescription ParseWorld(const std::string& xml, const std::string& file_name);

// The plane of an incline of `angle` rad rising along `heading` rad (about z), through
// (0, 0, height): n = R_z(heading) (-sin θ, 0, cos θ).
PlaneTerrain MakeIncline(double angle, double heading, double height, double friction);
// A finite ramp of `angle` rad whose foot edge (centre (foot_xy, foot_height) in I) runs out
// onto the flat and which rises along `heading` over `length` m (along the slope).
BoxTerrain MakeRamp(double angle, double heading, double length, double width, double thickness,
                    const Eigen::Vector2d& foot_xy, double friction, double foot_height = 0.0);

// The 2.5D heightfield of an OctoMap: one sample per voxel column at the finest resolution,
// height = top of its highest occupied voxel, `floor` where a column has none (NaN: the bottom
// of the lowest occupied voxel). Throws ConfigError when the file cannot be read or is empty.
HeightfieldTerrain OctomapToHeightfield(const std::string& bt_file, double floor, int line = 0);

}  // namespace skate::sim
