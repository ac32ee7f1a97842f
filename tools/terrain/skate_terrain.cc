// skate-terrain: writes an OctoMap (.bt) of a terrain described by a few numbers, so a
// scenario can run on a mapped terrain without a binary file in the repository. The build
// writes the shipped maps into <build>/data (configs/worlds name them; see world_description.h
// for how the simulator finds them).
//
//   skate-terrain OUT.bt --x -2 10 --y -2 2 --resolution 0.02 --height 0
//       a floor: one layer of occupied voxels whose tops are at `height`, over x and y (m)

#include <octomap/OcTree.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"skate-terrain: write an OctoMap (.bt) of a mapped floor", "skate-terrain"};
  std::string out;
  std::vector<double> x{-2.0, 10.0}, y{-2.0, 2.0};
  double resolution = 0.02, height = 0.0;
  app.add_option("out", out, "Output .bt file")->required();
  app.add_option("--x", x, "x extent, m (two numbers)")->expected(2);
  app.add_option("--y", y, "y extent, m (two numbers)")->expected(2);
  app.add_option("--resolution", resolution, "Voxel edge, m")->check(CLI::Range(0.005, 1.0));
  app.add_option("--height", height, "Height of the floor's top, m");
  CLI11_PARSE(app, argc, argv);
  if (!(x[1] > x[0]) || !(y[1] > y[0])) {
    std::fprintf(stderr, "skate-terrain: expected --x and --y as 'min max' with min < max\n");
    return 2;
  }
  octomap::OcTree tree(resolution);
  const double z = height - 0.5 * resolution;  // voxel centres half an edge below the top
  long voxels = 0;
  // Integer steps: accumulated rounding would skip or double a voxel and leave a hole.
  const long nx = std::lround((x[1] - x[0]) / resolution);
  const long ny = std::lround((y[1] - y[0]) / resolution);
  for (long i = 0; i < nx; ++i) {
    for (long j = 0; j < ny; ++j) {
      const double px = x[0] + (static_cast<double>(i) + 0.5) * resolution;
      const double py = y[0] + (static_cast<double>(j) + 0.5) * resolution;
      tree.updateNode(octomap::point3d(float(px), float(py), float(z)), true);
      ++voxels;
    }
  }
  tree.updateInnerOccupancy();
  // Every cell mapped once: the occupied leaves (one layer) cover the whole area.
  double area = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const double edge = it.getSize();
    if (tree.isNodeOccupied(*it)) area += edge * edge * edge / resolution;  // volume / layer
  }
  const double expected = static_cast<double>(nx * ny) * resolution * resolution;
  if (std::abs(area - expected) > 1e-6 * expected) {
    std::fprintf(stderr, "skate-terrain: the map covers %.6f m² of %.6f m² (voxel keys)\n", area,
                 expected);
    return 1;
  }
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  if (!tree.writeBinary(out)) {
    std::fprintf(stderr, "skate-terrain: cannot write %s\n", out.c_str());
    return 1;
  }
  std::fprintf(stderr, "skate-terrain: %s: %ld voxels of %.3f m\n", out.c_str(), voxels,
               resolution);
  return 0;
}
