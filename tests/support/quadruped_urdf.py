#!/usr/bin/env python3
"""Writes quadruped URDFs unlike the shipped ones, for `skate robot init` and the physics to
meet robots nobody tuned for (issue: bring your own robot).

Each robot varies, from a fixed seed: thigh and shank lengths (x0.8..x1.2 of ANYmal-B's), total
mass (25-55 kg, links in ANYmal's proportions), hip spacing, the foot frame's orientation in its
shank ("aligned": no rotation, so it pitches with the shank at a stance; "level": pitched so that
it is level at a typical stance, as the shipped URDF; "yawed": 90 deg about z), the knee layout
("x": front knees backward, hind forward, as ANYmal; "backward": every knee backward, as many
commercial quadrupeds; expressed by the knee joints' limits), joint axis signs, link and joint
naming, an adapter link between shank and foot (as ANYbotics' description), and the order of
the elements in the file. Effort limits scale with mass x leg length. Collision shapes are
primitives (a box on the base, cylinders on the legs, a sphere on the foot).

  quadruped_urdf.py --sample OUT_DIR      the test sample (six robots covering every axis)
  quadruped_urdf.py --seed N OUT.urdf     one random robot
"""
import argparse
import math
import os
import random

# ANYmal-B (configs/robots/anymal_b.urdf) as the reference.
REF_MASS = 30.428
REF = dict(base=16.8, hip=1.425, thigh=1.635, shank=0.207, foot=0.14)
REF_THIGH, REF_SHANK = 0.25, 0.32125
REF_EFFORT = 40.0

NAMING = {
    # leg prefix, joints (abduction, hip, knee), links (hip, thigh, shank, foot), adapter
    "anymal": dict(legs={"LF": "LF", "RF": "RF", "LH": "LH", "RH": "RH"},
                   joints=("{}_HAA", "{}_HFE", "{}_KFE"), links=("{}_HIP", "{}_THIGH", "{}_SHANK", "{}_FOOT"),
                   base="base", adapter="{}_ADAPTER"),
    "unitree": dict(legs={"LF": "FL", "RF": "FR", "LH": "RL", "RH": "RR"},
                    joints=("{}_hip_joint", "{}_thigh_joint", "{}_calf_joint"),
                    links=("{}_hip", "{}_thigh", "{}_calf", "{}_foot"), base="trunk",
                    adapter="{}_foot_adapter"),
    "words": dict(legs={"LF": "front_left", "RF": "front_right", "LH": "rear_left", "RH": "rear_right"},
                  joints=("{}_abduction", "{}_flexion", "{}_knee"),
                  links=("{}_shoulder", "{}_upper_leg", "{}_lower_leg", "{}_toe"), base="body",
                  adapter="{}_ankle"),
}

# The test sample: every axis's extremes, all three foot-frame orientations, both knee layouts,
# every naming, shuffled element order.
SAMPLE = [
    dict(name="gen_short_light", thigh=0.8, shank=0.8, mass=25.0, hip_x=0.24, hip_y=0.10,
         feet="aligned", knees="x", naming="anymal", flip=(), adapter=False, seed=11),
    dict(name="gen_long_heavy", thigh=1.2, shank=1.2, mass=55.0, hip_x=0.32, hip_y=0.13,
         feet="yawed", knees="backward", naming="unitree", flip=("knee",), adapter=False, seed=12),
    dict(name="gen_pitched_adapter", thigh=1.0, shank=1.0, mass=40.0, hip_x=0.277, hip_y=0.116,
         feet="level", knees="backward", naming="words", flip=("abduction",), adapter=True, seed=13),
    dict(name="gen_long_thigh", thigh=1.2, shank=0.8, mass=30.0, hip_x=0.30, hip_y=0.09,
         feet="yawed", knees="x", naming="unitree", flip=("hip",), adapter=True, seed=14),
    dict(name="gen_long_shank", thigh=0.8, shank=1.2, mass=50.0, hip_x=0.26, hip_y=0.12,
         feet="aligned", knees="backward", naming="anymal", flip=(), adapter=True, seed=15),
    dict(name="gen_all_flipped", thigh=1.1, shank=0.9, mass=35.0, hip_x=0.29, hip_y=0.105,
         feet="level", knees="x", naming="words", flip=("abduction", "hip", "knee"), adapter=False,
         seed=16),
]


def fmt(*v):
    return " ".join("%.6g" % x for x in v)


def cylinder_inertia(m, r, h):
    """About the COM, axis along z."""
    return (m * (3 * r * r + h * h) / 12.0, m * (3 * r * r + h * h) / 12.0, m * r * r / 2.0)


def inertial(m, xyz, ixx, iyy, izz):
    return ("    <inertial>\n      <origin xyz=\"%s\" rpy=\"0 0 0\"/>\n      <mass value=\"%.6g\"/>\n"
            "      <inertia ixx=\"%.6g\" ixy=\"0\" ixz=\"0\" iyy=\"%.6g\" iyz=\"0\" izz=\"%.6g\"/>\n"
            "    </inertial>\n" % (fmt(*xyz), m, ixx, iyy, izz))


def collision(xyz, rpy, geometry):
    return ("    <collision>\n      <origin xyz=\"%s\" rpy=\"%s\"/>\n      <geometry>\n        %s\n"
            "      </geometry>\n    </collision>\n" % (fmt(*xyz), fmt(*rpy), geometry))


def link(name, body=""):
    return "  <link name=\"%s\">\n%s  </link>\n" % (name, body)


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None):
    s = "  <joint name=\"%s\" type=\"%s\">\n    <parent link=\"%s\"/>\n    <child link=\"%s\"/>\n" % (
        name, kind, parent, child)
    s += "    <origin xyz=\"%s\" rpy=\"%s\"/>\n" % (fmt(*xyz), fmt(*rpy))
    if axis is not None:
        s += "    <axis xyz=\"%s\"/>\n" % fmt(*axis)
    if limit is not None:
        s += ("    <limit lower=\"%.4f\" upper=\"%.4f\" effort=\"%.4g\" velocity=\"12\"/>\n"
              "    <dynamics damping=\"0.05\" friction=\"0.0\"/>\n" % limit)
    return s + "  </joint>\n"


def robot(spec):
    rng = random.Random(spec["seed"])
    n = NAMING[spec["naming"]]
    scale = spec["mass"] / REF_MASS
    lt, ls = REF_THIGH * spec["thigh"], REF_SHANK * spec["shank"]
    effort = REF_EFFORT * scale * (lt + ls) / (REF_THIGH + REF_SHANK)
    elements = []  # (name, text), shuffled at the end
    base = n["base"]
    bx, by, bz = 2 * spec["hip_x"] - 0.02, 2 * spec["hip_y"] + 0.04, 0.24
    mb = REF["base"] * scale
    elements.append(link(base, inertial(mb, (0, 0, 0.05), mb * (by * by + bz * bz) / 12,
                                        mb * (bx * bx + bz * bz) / 12, mb * (bx * bx + by * by) / 12) +
                         collision((0, 0, 0.08), (0, 0, 0), "<box size=\"%s\"/>" % fmt(bx, by, bz))))
    for leg in ("LF", "RF", "LH", "RH"):
        p = n["legs"][leg]
        front = leg[1] == "F"
        side = 1.0 if leg[0] == "L" else -1.0
        fx = 1.0 if front else -1.0
        haa, hfe, kfe = (j.format(p) for j in n["joints"])
        hip_l, thigh_l, shank_l, foot_l = (l.format(p) for l in n["links"])
        s_haa = -1.0 if "abduction" in spec["flip"] else 1.0
        s_hfe = -1.0 if "hip" in spec["flip"] else 1.0
        s_kfe = -1.0 if "knee" in spec["flip"] else 1.0
        # Knee backward: rotating the knee by a negative angle about +y (ANYmal's front legs).
        backward = front or spec["knees"] == "backward"
        lo, hi = (-2.6, -0.05) if backward else (0.05, 2.6)
        if s_kfe < 0:
            lo, hi = -hi, -lo
        elements.append(joint(haa, "revolute", base, hip_l, (fx * spec["hip_x"], side * spec["hip_y"], 0),
                              axis=(s_haa, 0, 0), limit=(-0.72, 0.72, effort)))
        mh = REF["hip"] * scale
        ih = cylinder_inertia(mh, 0.05, 0.1)
        elements.append(link(hip_l, inertial(mh, (fx * 0.0635, side * 0.012, 0), ih[0], ih[2], ih[1]) +
                             collision((fx * 0.0635, side * 0.012, 0), (1.570796, 0, 0),
                                       "<cylinder radius=\"0.05\" length=\"0.1\"/>")))
        elements.append(joint(hfe, "revolute", hip_l, thigh_l, (fx * 0.0635, side * 0.041, 0),
                              axis=(0, s_hfe, 0), limit=(-3.5, 3.5, effort)))
        mt = REF["thigh"] * scale
        it = cylinder_inertia(mt, 0.04, lt)
        elements.append(link(thigh_l, inertial(mt, (0, side * 0.06, -0.5 * lt), it[0], it[1], it[2]) +
                             collision((0, side * 0.06, -0.5 * lt), (0, 0, 0),
                                       "<cylinder radius=\"0.035\" length=\"%.4f\"/>" % (0.7 * lt))))
        elements.append(joint(kfe, "revolute", thigh_l, shank_l, (0, side * 0.1, -lt),
                              axis=(0, s_kfe, 0), limit=(lo, hi, effort)))
        ms = REF["shank"] * scale
        i_s = cylinder_inertia(ms, 0.02, ls)
        elements.append(link(shank_l, inertial(ms, (0, 0, -0.5 * ls), i_s[0], i_s[1], i_s[2]) +
                             collision((0, 0, -0.5 * ls), (0, 0, 0),
                                       "<cylinder radius=\"0.02\" length=\"%.4f\"/>" % (0.7 * ls))))
        # The foot frame's orientation in the shank.
        rpy = {"aligned": (0, 0, 0), "level": (0, fx * 0.4, 0), "yawed": (0, 0, math.pi / 2)}[spec["feet"]]
        mf = REF["foot"] * scale
        foot_body = inertial(mf, (0, 0, 0), 0.4 * mf * 0.031 ** 2, 0.4 * mf * 0.031 ** 2, 0.4 * mf * 0.031 ** 2) + \
            collision((0, 0, 0), (0, 0, 0), "<sphere radius=\"0.031\"/>")
        if spec["adapter"]:
            adapter = n["adapter"].format(p)
            elements.append(joint(adapter + "_to_shank", "fixed", shank_l, adapter, (0, 0, -ls + 0.03)))
            elements.append(link(adapter))
            elements.append(joint(foot_l + "_fixed", "fixed", adapter, foot_l, (0, 0, -0.03), rpy))
        else:
            elements.append(joint(foot_l + "_fixed", "fixed", shank_l, foot_l, (0, 0, -ls), rpy))
        elements.append(link(foot_l, foot_body))
    rng.shuffle(elements)
    header = ("<?xml version=\"1.0\"?>\n<!-- Generated by tests/support/quadruped_urdf.py: %s (%s) -->\n"
              % (spec["name"], ", ".join("%s=%s" % (k, spec[k]) for k in sorted(spec) if k != "name")))
    return header + "<robot name=\"%s\">\n%s</robot>\n" % (spec["name"], "".join(elements))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sample", metavar="OUT_DIR")
    ap.add_argument("--seed", type=int)
    ap.add_argument("out", nargs="?")
    a = ap.parse_args()
    if a.sample:
        os.makedirs(a.sample, exist_ok=True)
        for spec in SAMPLE:
            with open(os.path.join(a.sample, spec["name"] + ".urdf"), "w") as f:
                f.write(robot(spec))
            print(spec["name"])
        return
    if a.seed is None or not a.out:
        ap.error("give --sample OUT_DIR, or --seed N OUT.urdf")
    rng = random.Random(a.seed)
    spec = dict(name="gen_seed_%d" % a.seed, thigh=rng.uniform(0.8, 1.2), shank=rng.uniform(0.8, 1.2),
                mass=rng.uniform(25, 55), hip_x=rng.uniform(0.24, 0.32), hip_y=rng.uniform(0.09, 0.13),
                feet=rng.choice(["aligned", "level", "yawed"]), knees=rng.choice(["x", "backward"]),
                naming=rng.choice(sorted(NAMING)),
                flip=tuple(j for j in ("abduction", "hip", "knee") if rng.random() < 0.5),
                adapter=rng.random() < 0.5, seed=a.seed)
    with open(a.out, "w") as f:
        f.write(robot(spec))


if __name__ == "__main__":
    main()
