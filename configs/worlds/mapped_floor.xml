<?xml version="1.0"?>
<!-- A floor known only from a map: the OctoMap mapped_floor.bt (10 cm voxels over x -2..12 m,
     y -2..2 m, tops at z = 0; the build writes it with skate-terrain into <build>/data), as
     the simulator's 2.5D columns (boxes of equal height merged). No infinite ground plane:
     off the map there is nothing. -->
<skate_world name="mapped_floor" format="1">
  <octomap file="mapped_floor.bt" mode="columns" friction="0.8"/>
</skate_world>
