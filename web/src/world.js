// The world of the run (skate view's export of its world file): infinite planes (ground,
// incline) drawn as large squares around the torso's path, boxes (ramps, platforms) and
// heightfields (also an OctoMap's 2.5D surface).

import * as THREE from 'three';
import {decodeFloat32} from './frames.js';

function checkerTexture() {
  const size = 2;
  const pixels = new Uint8Array([200, 205, 210, 255, 170, 176, 184, 255,
                                 170, 176, 184, 255, 200, 205, 210, 255]);
  const texture = new THREE.DataTexture(pixels, size, size);
  texture.magFilter = THREE.NearestFilter;
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.needsUpdate = true;
  return texture;
}

export function buildWorld(world, bounds) {
  const group = new THREE.Group();
  const centre = bounds.min.clone().add(bounds.max).multiplyScalar(0.5);
  const half = 10 + Math.max(bounds.max.x - bounds.min.x, bounds.max.y - bounds.min.y);
  for (const plane of world.planes) {
    // A square of the plane (n·p = offset) centred below the path's centre; 1 m checks.
    const texture = checkerTexture();
    texture.repeat.set(half, half);
    const mesh = new THREE.Mesh(new THREE.PlaneGeometry(2 * half, 2 * half),
                                new THREE.MeshStandardMaterial({map: texture}));
    const n = new THREE.Vector3(plane.n[0], plane.n[1], plane.n[2]).normalize();
    const foot = centre.clone().sub(n.clone().multiplyScalar(n.dot(centre) - plane.offset));
    mesh.position.copy(foot);
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
    mesh.name = 'plane';
    group.add(mesh);
  }
  for (const box of world.boxes) {
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(box.size[0], box.size[1], box.size[2]),
                                new THREE.MeshStandardMaterial({color: 0xb08d57}));
    mesh.position.set(box.p[0], box.p[1], box.p[2]);
    mesh.quaternion.set(box.q[0], box.q[1], box.q[2], box.q[3]);
    mesh.name = 'box';
    group.add(mesh);
  }
  for (const field of world.heightfields) {
    const heights = decodeFloat32(field.heights);
    const geometry = new THREE.BufferGeometry();
    const positions = new Float32Array(field.columns * field.rows * 3);
    for (let j = 0; j < field.rows; ++j) {
      for (let i = 0; i < field.columns; ++i) {
        const o = (j * field.columns + i) * 3;
        positions[o] = field.origin[0] + i * field.spacing[0];
        positions[o + 1] = field.origin[1] + j * field.spacing[1];
        positions[o + 2] = heights[j * field.columns + i];
      }
    }
    const index = [];
    for (let j = 0; j + 1 < field.rows; ++j) {
      for (let i = 0; i + 1 < field.columns; ++i) {
        const a = j * field.columns + i;
        index.push(a, a + 1, a + field.columns, a + 1, a + field.columns + 1, a + field.columns);
      }
    }
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(index);
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial(
        {color: 0x9e9d89, side: THREE.DoubleSide, flatShading: true}));
    mesh.name = 'heightfield';
    group.add(mesh);
  }
  return group;
}
