// The robot: every URDF link's shapes (boxes, cylinders, spheres, meshes) on its body, every leg's skate
// primitives on its foot (mount) frame, and the contact forces as arrows.

import * as THREE from 'three';
import {decodeFloat32} from './frames.js';

const kLinkColour = 0x8a939c;
const kSkateColours = {wheel: 0x1f4e8c, blade: 0x6fa8dc, claw: 0xc0392b, sphere: 0x2e7d32,
                       mount: 0x444444};
// Arrow colours by contact kind (frames.js): wheel or blade, claw, point foot.
const kForceColours = {1: 0x1565c0, 2: 0xd32f2f, 3: 0x2e7d32};
const kNewtonsPerMetre = 400;  // arrow length scale
// The plan's ghosts: the planned torso's edges (and, lit, a translucent fill), and each leg's
// planned contact point coloured by its planned phase: stance, push, swing.
export const kGhostColour = 0x2962ff;
const kFootholdColours = {0: 0x00c853, 1: 0xd50000, 2: 0xff6d00};

function placed(mesh, p, q) {
  mesh.position.set(p[0], p[1], p[2]);
  mesh.quaternion.set(q[0], q[1], q[2], q[3]);
  return mesh;
}

function linkMesh(shape, material) {
  let geometry;
  const s = shape.size;
  if (shape.kind === 'box') {
    geometry = new THREE.BoxGeometry(s[0], s[1], s[2]);
  } else if (shape.kind === 'mesh') {
    // Triangles as the C++ side read them (STL or COLLADA, scaled, in the visual's frame).
    geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(decodeFloat32(shape.triangles), 3));
    geometry.computeVertexNormals();
  } else if (shape.kind === 'cylinder') {
    geometry = new THREE.CylinderGeometry(s[0], s[0], s[1], 24);
    geometry.rotateX(Math.PI / 2);  // URDF cylinders lie along z, three.js's along y
  } else {
    geometry = new THREE.SphereGeometry(s[0], 20, 12);
  }
  return placed(new THREE.Mesh(geometry, material), shape.p, shape.q);
}

function skateMesh(shape) {
  const material = new THREE.MeshStandardMaterial({color: kSkateColours[shape.kind] || 0x444444});
  let geometry;
  if (shape.kind === 'wheel') {
    geometry = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.width || 0.02, 24);
  } else if (shape.kind === 'blade') {
    // An arc of radius r in P's x-z plane: drawn as its lowest stretch, a thin bar.
    geometry = new THREE.BoxGeometry(shape.length, shape.width || 0.005, 0.02);
    geometry.translate(0, 0, -shape.radius + 0.01);
  } else if (shape.kind === 'mount') {
    geometry = new THREE.BoxGeometry(0.03, 0.03, 0.01);
  } else {
    geometry = new THREE.SphereGeometry(Math.max(shape.radius, 0.005), 16, 10);
  }
  return placed(new THREE.Mesh(geometry, material), shape.p, shape.q);
}

export function buildRobot(data, options) {
  const group = new THREE.Group();
  const bodies = data.bodies.map(() => {
    const g = new THREE.Group();
    group.add(g);
    return g;
  });
  const linkMaterial = new THREE.MeshStandardMaterial({color: kLinkColour});
  const torsoMaterial = options.unlitTorso ?
      new THREE.MeshBasicMaterial({color: options.torsoColour}) :
      new THREE.MeshStandardMaterial({color: options.torsoColour});
  for (const shape of data.shapes) {
    bodies[shape.body].add(linkMesh(shape, shape.body === 0 ? torsoMaterial : linkMaterial));
  }
  const feet = data.legs.map((leg) => {
    const g = new THREE.Group();
    for (const shape of leg.shapes) g.add(skateMesh(shape));
    group.add(g);
    return g;
  });
  const arrows = data.legs.map(() => {
    const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1,
                                    0x000000, 0.05, 0.03);
    a.visible = false;
    group.add(a);
    return a;
  });
  // The commanded (black) and estimated (purple) torso velocity, from above the torso.
  const velocityArrows = {commanded: 0x212121, estimated: 0x8e24aa};
  for (const which of Object.keys(velocityArrows)) {
    const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1,
                                    velocityArrows[which], 0.06, 0.04);
    a.visible = false;
    group.add(a);
    velocityArrows[which] = a;
  }
  // The plan's ghosts (drawn when the frames have a plan).
  const ghost = new THREE.Group();
  const edgeMaterial = new THREE.LineBasicMaterial({color: kGhostColour});
  const fillMaterial = new THREE.MeshBasicMaterial({color: kGhostColour, transparent: true,
                                                    opacity: 0.25, depthWrite: false});
  for (const shape of data.shapes.filter((sh) => sh.body === 0)) {
    const solid = linkMesh(shape, fillMaterial);
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(solid.geometry), edgeMaterial);
    placed(edges, shape.p, shape.q);
    if (!options.unlitTorso) ghost.add(solid);  // the fixed camera's pixels stay unblended
    ghost.add(edges);
  }
  ghost.visible = false;
  group.add(ghost);
  const footholds = data.legs.map(() => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.02, 12, 8),
                             new THREE.MeshBasicMaterial({color: kFootholdColours[0]}));
    m.visible = false;
    group.add(m);
    return m;
  });
  const direction = new THREE.Vector3();
  const velocity = new THREE.Vector3();
  function pose(frames, k, showForces, showVelocities, showPlan) {
    const plan = showPlan && frames.hasPlan();
    ghost.visible = plan;
    if (plan) frames.planPose(k, ghost.position, ghost.quaternion);
    footholds.forEach((m, leg) => {
      m.visible = plan;
      if (!plan) return;
      const f = frames.foothold(k, leg);
      m.position.copy(f.point);
      m.material.color.setHex(kFootholdColours[f.phase] ?? 0x000000);
    });
    bodies.forEach((g, b) => frames.bodyPose(k, b, g.position, g.quaternion));
    feet.forEach((g, leg) => frames.footPose(k, leg, g.position, g.quaternion));
    arrows.forEach((arrow, leg) => {
      const c = frames.contact(k, leg);
      const magnitude = c.force.length();
      arrow.visible = showForces && c.kind > 0 && magnitude > 1.0;
      if (!arrow.visible) return;
      direction.copy(c.force).divideScalar(magnitude);
      arrow.position.copy(c.point);
      arrow.setDirection(direction);
      arrow.setLength(magnitude / kNewtonsPerMetre, 0.04, 0.025);
      arrow.setColor(kForceColours[c.kind] || 0x000000);
    });
    const torso = frames.torsoPosition(k);
    for (const [which, arrow] of Object.entries(velocityArrows)) {
      frames.velocity(k, which, velocity);
      const speed = velocity.length();
      arrow.visible = showVelocities && speed > 0.02;
      if (!arrow.visible) continue;
      arrow.position.copy(torso).add(new THREE.Vector3(0, 0, 0.35));
      arrow.setDirection(velocity.divideScalar(speed));
      arrow.setLength(Math.max(0.1, speed), 0.06, 0.04);  // 1 m per m/s
    }
  }
  return {group, pose, ghost, footholds};
}
