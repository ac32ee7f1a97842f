#pragma once
// The static part of a replay: the robot's link shapes on its bodies (the URDF's visual
// geometry, its collision geometry for a link without; boxes, cylinders, spheres and STL or
// COLLADA meshes, mesh_file.h), each leg's skate primitives on its
// foot (mount) frame, and the world's terrain, as the JSON data.js carries (web/src/robot.js and
// world.js draw them).

#include <string>
#include <vector>

#include "skate/evaluation/json_file.h"
#include "skate/robot_setup.h"
#include "skate/sim/world_description.h"

namespace skate::view {

struct SceneExport {
  evaluation::Json bodies;           // [{link}] in model body order (0: the torso)
  evaluation::Json shapes;           // [{body, kind, size, p, q}]
  evaluation::Json legs;             // [{name, shapes: [{kind, radius, width, length, p, q}]}]
  std::vector<std::string> skipped;  // "LINK: why" for each geometry not drawn (a mesh not
                                     // found or not readable)
};

// Throws ConfigError naming the URDF and link when the URDF cannot be read.
SceneExport ExportRobot(const ConfiguredRobot& robot);

// {planes: [{n, offset}], boxes: [{p, q, size}], heightfields: [{origin, spacing, columns,
// rows, heights (base64 float32)}]}; an OctoMap as its 2.5D heightfield.
evaluation::Json ExportWorld(const sim::WorldDescription& world);

}  // namespace skate::view
