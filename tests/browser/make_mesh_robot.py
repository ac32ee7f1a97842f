#!/usr/bin/env python3
"""Writes a copy of ANYmal B whose torso and shanks are drawn from mesh files, for the browser
test of mesh geometry (mesh_test.sh):

  OUT/skate_mesh_test/meshes/torso.dae   the torso box (0.531 x 0.27 x 0.24 m) as COLLADA in
                                          millimetres, Y up, as quads (<polylist>), placed by a
                                          node <translate> of 100 mm that the URDF's visual
                                          origin takes back: drawn right only if the unit, the
                                          up axis and the node transform are all applied
  OUT/skate_mesh_test/meshes/shank.stl   a shank bar in millimetres (binary STL), scaled by the
                                          URDF's scale="0.001 0.001 0.001"
  OUT/skate_mesh_test/urdf/anymal_b_mesh.urdf   the URDF, meshes by package://skate_mesh_test/
  OUT/robot.xml, OUT/scenario.xml        the wheel robot and the short straight scenario on it

  make_mesh_robot.py SOURCE_DIR OUT
"""
import os
import re
import struct
import sys

src, out = sys.argv[1], sys.argv[2]
pkg = os.path.join(out, "skate_mesh_test")
os.makedirs(os.path.join(pkg, "meshes"), exist_ok=True)
os.makedirs(os.path.join(pkg, "urdf"), exist_ok=True)


def box_corners(sx, sy, sz):
    return [(x * sx / 2, y * sy / 2, z * sz / 2) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]


# The six faces of a box as quads of corner indices (outward, counter-clockwise).
QUADS = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]

# COLLADA, Y up, mm: URDF x = DAE x, URDF y = -DAE z, URDF z = DAE y.
# Centred 100 mm behind the node's origin: the node's <translate> puts it back.
corners = [(x - 100.0, y, z) for (x, y, z) in box_corners(531.0, 240.0, 270.0)]
positions = " ".join("%g %g %g" % c for c in corners)
indices = " ".join(str(i) for q in QUADS for i in q)
dae = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="torso-mesh" name="torso">
      <mesh>
        <source id="torso-positions">
          <float_array id="torso-positions-array" count="24">{positions}</float_array>
          <technique_common>
            <accessor source="#torso-positions-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="torso-vertices"><input semantic="POSITION" source="#torso-positions"/></vertices>
        <polylist count="6">
          <input semantic="VERTEX" source="#torso-vertices" offset="0"/>
          <vcount>4 4 4 4 4 4</vcount>
          <p>{indices}</p>
        </polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="torso" name="torso">
        <translate>100 0 0</translate>
        <instance_geometry url="#torso-mesh"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"""
open(os.path.join(pkg, "meshes", "torso.dae"), "w").write(dae)

# Binary STL, mm: a 40 x 40 x 267 mm bar along z.
bar = box_corners(40.0, 40.0, 267.0)
triangles = [(bar[q[0]], bar[q[1]], bar[q[2]]) for q in QUADS] + \
            [(bar[q[0]], bar[q[2]], bar[q[3]]) for q in QUADS]
with open(os.path.join(pkg, "meshes", "shank.stl"), "wb") as f:
    f.write(b"skate mesh test".ljust(80, b"\0"))
    f.write(struct.pack("<I", len(triangles)))
    for t in triangles:
        f.write(struct.pack("<3f", 0, 0, 0))
        for v in t:
            f.write(struct.pack("<3f", *v))
        f.write(b"\0\0")

urdf = open(os.path.join(src, "configs/robots/anymal_b.urdf")).read()
# The torso's visual box (the collision keeps its own) and every shank's visual cylinder.
torso = re.compile(r'(<visual>\s*<origin xyz=")0 0 0.08(" rpy="0 0 0"/>\s*<geometry>\s*)'
                   r'<box size="0.531 0.27 0.24"/>')
urdf, n = torso.subn(r'\g<1>0 0 0.08\g<2><mesh filename="package://skate_mesh_test/meshes/torso.dae"/>', urdf)
assert n == 1, "the torso's visual box was not found"
shank = re.compile(r'(<visual>\s*<origin [^>]*/>\s*<geometry>\s*)'
                   r'<cylinder radius="0.02" length="0.267048"/>')
urdf, n = shank.subn(r'\g<1><mesh filename="package://skate_mesh_test/meshes/shank.stl" '
                     r'scale="0.001 0.001 0.001"/>', urdf)
assert n == 4, "expected four shank visuals, found %d" % n
open(os.path.join(pkg, "urdf", "anymal_b_mesh.urdf"), "w").write(urdf)

robot = open(os.path.join(src, "configs/robots/anymal_b_wheels.xml")).read()
robot, n = re.subn(r'<urdf file="[^"]*"/>',
                   '<urdf file="%s"/>' % os.path.join(pkg, "urdf", "anymal_b_mesh.urdf"), robot)
assert n == 1
open(os.path.join(out, "robot.xml"), "w").write(robot)
scenario_dir = os.path.join(src, "tests/browser/scenarios")
scenario = open(os.path.join(scenario_dir, "wheels_straight_short.xml")).read()
scenario = scenario.replace('<robot config="../../../configs/robots/anymal_b_wheels.xml"/>',
                            '<robot config="%s"/>' % os.path.join(out, "robot.xml"))
scenario = scenario.replace('file="../../../configs/worlds/flat.xml"',
                            'file="%s"' % os.path.join(src, "configs/worlds/flat.xml"))
assert os.path.join(out, "robot.xml") in scenario
open(os.path.join(out, "scenario.xml"), "w").write(scenario)
print(os.path.join(out, "scenario.xml"))
