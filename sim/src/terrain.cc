#include "terrain.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "robot_builder.h"
#include "skate/config/config_error.h"

namespace skate::sim {

double HeightfieldTerrain::MinHeight() const {
  return heights.empty() ? 0.0 : *std::min_element(heights.begin(), heights.end());
}
double HeightfieldTerrain::MaxHeight() const {
  return heights.empty() ? 0.0 : *std::max_element(heights.begin(), heights.end());
}

namespace {

struct Voxel {
  Eigen::Vector3d center;
  double size;
};

std::vector<Voxel> ReadOccupiedVoxels(const std::string& file, int line, double* resolution) {
  octomap::OcTree tree(0.1);
  if (!tree.readBinary(file)) {
    throw ConfigError(file, 0, "<octomap> at line " + std::to_string(line),
                      "cannot read the OctoMap binary (.bt) file");
  }
  *resolution = tree.getResolution();
  std::vector<Voxel> voxels;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    voxels.push_back({Eigen::Vector3d(c.x(), c.y(), c.z()), it.getSize()});
  }
  if (voxels.empty()) {
    throw ConfigError(file, 0, "<octomap> at line " + std::to_string(line),
                      "the OctoMap has no occupied voxel");
  }
  return voxels;
}

}  // namespace

HeightfieldTerrain OctomapToHeightfield(const std::string& bt_file, double floor, int line) {
  double res = 0.0;
  const std::vector<Voxel> voxels = ReadOccupiedVoxels(bt_file, line, &res);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const Voxel& v : voxels) {
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * v.size);
    lo = lo.cwiseMin(v.center - half);
    hi = hi.cwiseMax(v.center + half);
  }
  const double floor_z = std::isnan(floor) ? lo.z() : floor;
  // One sample per finest-resolution column, at the column's centre, and one ring of floor
  // samples around the map: its edges drop to the floor over one cell.
  const int nx = static_cast<int>(std::lround((hi.x() - lo.x()) / res));
  const int ny = static_cast<int>(std::lround((hi.y() - lo.y()) / res));
  HeightfieldTerrain hf;
  hf.columns = nx + 2;
  hf.rows = ny + 2;
  hf.spacing = Eigen::Vector2d(res, res);
  hf.origin = Eigen::Vector2d(lo.x() - 0.5 * res, lo.y() - 0.5 * res);
  hf.heights.assign(static_cast<size_t>(hf.columns) * hf.rows, floor_z);
  hf.line = line;
  std::vector<char> has_voxel(hf.heights.size(), 0);
  for (const Voxel& v : voxels) {
    const int n = std::max(1, static_cast<int>(std::lround(v.size / res)));
    const int i0 = static_cast<int>(std::lround((v.center.x() - 0.5 * v.size - lo.x()) / res));
    const int j0 = static_cast<int>(std::lround((v.center.y() - 0.5 * v.size - lo.y()) / res));
    const double top = v.center.z() + 0.5 * v.size;
    for (int j = j0; j < j0 + n; ++j) {
      for (int i = i0; i < i0 + n; ++i) {
        const size_t k = static_cast<size_t>(j + 1) * hf.columns + (i + 1);
        // A column's first voxel replaces the floor; more voxels can only raise it.
        hf.heights[k] = has_voxel[k] ? std::max(hf.heights[k], top) : top;
        has_voxel[k] = 1;
      }
    }
  }
  return hf;
}

namespace internal {
namespace {

void AddObject(BuiltTerrain* t, std::unique_ptr<btCollisionShape> shape, const btTransform& X,
               double friction) {
  auto object = std::make_unique<btCollisionObject>();
  object->setCollisionShape(shape.get());
  object->setWorldTransform(X);
  object->setFriction(btScalar(friction));
  object->setRestitution(0);
  object->setUserIndex(-1);
  object->setUserIndex2(0);
  t->shapes.push_back(std::move(shape));
  t->objects.push_back(std::move(object));
}

void AddHeightfield(BuiltTerrain* t, const HeightfieldTerrain& hf, const std::string& file) {
  if (hf.columns < 2 || hf.rows < 2 ||
      hf.heights.size() != static_cast<size_t>(hf.columns) * hf.rows) {
    throw ConfigError(file, hf.line, "<heightfield>",
                      "expected at least 2 x 2 samples and columns x rows heights");
  }
  t->heights.push_back(std::make_unique<std::vector<double>>(hf.heights));
  double min_h = hf.MinHeight();
  double max_h = hf.MaxHeight();
  if (max_h - min_h < 1e-3) max_h = min_h + 1e-3;  // a flat field still needs a thick AABB
  auto shape = std::make_unique<btHeightfieldTerrainShape>(
      hf.columns, hf.rows, t->heights.back()->data(), btScalar(min_h), btScalar(max_h),
      /*upAxis=*/2, /*flipQuadEdges=*/false);
  // Bullet's grid has unit spacing and is centred on its bounding box.
  shape->setLocalScaling(btVector3(btScalar(hf.spacing.x()), btScalar(hf.spacing.y()), 1));
  const btVector3 centre(btScalar(hf.origin.x() + 0.5 * (hf.columns - 1) * hf.spacing.x()),
                         btScalar(hf.origin.y() + 0.5 * (hf.rows - 1) * hf.spacing.y()),
                         btScalar(0.5 * (min_h + max_h)));
  AddObject(t, std::move(shape), btTransform(btQuaternion::getIdentity(), centre), hf.friction);
}

void AddVoxelBoxes(BuiltTerrain* t, const OctomapTerrain& o) {
  double res = 0.0;
  const std::vector<Voxel> voxels = ReadOccupiedVoxels(o.file, o.line, &res);
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true);
  std::map<double, btBoxShape*> boxes;  // one shape per voxel size
  for (const Voxel& v : voxels) {
    btBoxShape*& box = boxes[v.size];
    if (box == nullptr) {
      const btScalar h = btScalar(0.5 * v.size);
      auto shape = std::make_unique<btBoxShape>(btVector3(h, h, h));
      box = shape.get();
      t->shapes.push_back(std::move(shape));
    }
    compound->addChildShape(btTransform(btQuaternion::getIdentity(), ToBullet(v.center)), box);
  }
  AddObject(t, std::move(compound), btTransform::getIdentity(), o.friction);
}

// The 2.5D map as boxes from the floor up, one per maximal rectangle of columns of the same
// height (greedy: along x, then as many rows as match): a flat area is one box, so a wheel
// meets an edge only where the ground really steps (on a heightfield or per-voxel boxes small
// wheels hit every cell's inner edges).
void AddMergedColumns(BuiltTerrain* t, const OctomapTerrain& o) {
  const HeightfieldTerrain hf = OctomapToHeightfield(o.file, o.floor, o.line);
  const double floor_z = hf.MinHeight();
  const int nx = hf.columns, ny = hf.rows;
  auto height = [&](int i, int j) { return hf.heights[static_cast<size_t>(j) * nx + i]; };
  std::vector<char> done(hf.heights.size(), 0);
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true);
  const double res = hf.spacing.x();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double top = height(i, j);
      if (done[static_cast<size_t>(j) * nx + i] || top - floor_z < 1e-9) continue;
      int i1 = i;
      while (i1 + 1 < nx && !done[static_cast<size_t>(j) * nx + i1 + 1] && height(i1 + 1, j) == top)
        ++i1;
      int j1 = j;
      for (bool grow = true; grow && j1 + 1 < ny;) {
        for (int k = i; k <= i1 && grow; ++k) {
          grow = !done[static_cast<size_t>(j1 + 1) * nx + k] && height(k, j1 + 1) == top;
        }
        if (grow) ++j1;
      }
      for (int jj = j; jj <= j1; ++jj) {
        for (int ii = i; ii <= i1; ++ii) done[static_cast<size_t>(jj) * nx + ii] = 1;
      }
      // Sample (i, j) is the centre of its column's cell.
      const Eigen::Vector3d size((i1 - i + 1) * res, (j1 - j + 1) * res, top - floor_z);
      const Eigen::Vector3d centre(hf.origin.x() + 0.5 * (i + i1) * res,
                                   hf.origin.y() + 0.5 * (j + j1) * res, 0.5 * (top + floor_z));
      auto box = std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * size)));
      compound->addChildShape(btTransform(btQuaternion::getIdentity(), ToBullet(centre)),
                              box.get());
      t->shapes.push_back(std::move(box));
    }
  }
  if (compound->getNumChildShapes() == 0) {
    throw ConfigError(o.file, 0, "<octomap> at line " + std::to_string(o.line),
                      "the OctoMap has no column above its floor");
  }
  AddObject(t, std::move(compound), btTransform::getIdentity(), o.friction);
}

}  // namespace

BuiltTerrain BuildTerrain(const WorldDescription& world) {
  BuiltTerrain t;
  for (const PlaneTerrain& p : world.planes) {
    AddObject(
        &t, std::make_unique<btStaticPlaneShape>(ToBullet(p.n_I.normalized()), btScalar(p.offset)),
        btTransform::getIdentity(), p.friction);
  }
  for (const BoxTerrain& b : world.boxes) {
    AddObject(&t, std::make_unique<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * b.size))),
              ToBullet(b.X_IR), b.friction);
  }
  for (const HeightfieldTerrain& hf : world.heightfields) AddHeightfield(&t, hf, world.file);
  for (const OctomapTerrain& o : world.octomaps) {
    if (o.mode == OctomapTerrain::Mode::kHeightfield) {
      HeightfieldTerrain hf = OctomapToHeightfield(o.file, o.floor, o.line);
      hf.friction = o.friction;
      AddHeightfield(&t, hf, o.file);
    } else if (o.mode == OctomapTerrain::Mode::kColumns) {
      AddMergedColumns(&t, o);
    } else {
      AddVoxelBoxes(&t, o);
    }
  }
  return t;
}

}  // namespace internal
}  // namespace skate::sim
