#pragma once
// World description -> static Bullet collision objects.

#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "skate/sim/world_description.h"

namespace skate::sim::internal {

struct BuiltTerrain {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  // Bullet's heightfield keeps a pointer to its samples: they live here.
  std::vector<std::unique_ptr<std::vector<double>>> heights;
};

// Throws ConfigError (an unreadable OctoMap, an empty heightfield).
BuiltTerrain BuildTerrain(const WorldDescription& world);

}  // namespace skate::sim::internal
