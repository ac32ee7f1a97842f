// The run's frames in window.SKATE_DATA: base64 little-endian Float32 arrays at data.rate_hz
// (skate view's data.js), and the lookups the scene and the plots need.

import * as THREE from 'three';

export function decodeFloat32(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

export class Frames {
  constructor(data) {
    this.times = decodeFloat32(data.time);
    this.count = this.times.length;
    if (this.count === 0) throw new Error('the run has no frames');
    this.t0 = this.times[0];
    this.t1 = this.times[this.count - 1];
    this.numBodies = data.bodies.length;
    this.numLegs = data.legs.length;
    this.bodyPoses = decodeFloat32(data.body_poses);
    this.footPoses = decodeFloat32(data.foot_poses);
    this.contacts = decodeFloat32(data.contacts);
    this.velocities = decodeFloat32(data.velocities);
    // The plan (absent from a live view and from replays older than it).
    this.planPoses = data.plan_poses ? decodeFloat32(data.plan_poses) : null;
    this.footholds = data.footholds ? decodeFloat32(data.footholds) : null;
    const expect = (array, per, what) => {
      if (array.length !== this.count * per) {
        throw new Error(`data.js: ${what} has ${array.length} values, expected ${this.count * per}`);
      }
    };
    expect(this.bodyPoses, 7 * this.numBodies, 'body_poses');
    expect(this.footPoses, 7 * this.numLegs, 'foot_poses');
    expect(this.contacts, 7 * this.numLegs, 'contacts');
    expect(this.velocities, 6, 'velocities');
    if (this.planPoses) expect(this.planPoses, 7, 'plan_poses');
    if (this.footholds) expect(this.footholds, 4 * this.numLegs, 'footholds');
  }
  hasPlan() { return this.planPoses !== null && this.footholds !== null; }
  // The planned torso P in frame k (placed about the true torso by the plan's offset from the
  // estimate: its distance from the robot is the tracking error).
  planPose(k, position, quaternion) {
    const o = k * 7, a = this.planPoses;
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  }
  // {point, phase}: leg's planned contact point (in I) and planned phase (skate::LegPhase:
  // 0 stance, 1 push, 2 swing).
  foothold(k, leg) {
    const o = (k * this.numLegs + leg) * 4, a = this.footholds;
    return {point: new THREE.Vector3(a[o], a[o + 1], a[o + 2]), phase: a[o + 3]};
  }
  // The frame nearest to time t (frames are evenly spaced from t0).
  index(t) {
    const k = Math.round((t - this.t0) / (this.t1 - this.t0 || 1) * (this.count - 1));
    return Math.min(this.count - 1, Math.max(0, k));
  }
  time(k) { return this.times[k]; }
  // Position and orientation of body b (0: the torso) in frame k.
  bodyPose(k, b, position, quaternion) {
    const o = (k * this.numBodies + b) * 7;
    const a = this.bodyPoses;
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  }
  footPose(k, leg, position, quaternion) {
    const o = (k * this.numLegs + leg) * 7;
    const a = this.footPoses;
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  }
  // {point, force, kind}: kind 0 no contact, 1 wheel or blade, 2 claw, 3 foot.
  contact(k, leg) {
    const o = (k * this.numLegs + leg) * 7;
    const a = this.contacts;
    return {
      point: new THREE.Vector3(a[o], a[o + 1], a[o + 2]),
      force: new THREE.Vector3(a[o + 3], a[o + 4], a[o + 5]),
      kind: a[o + 6],
    };
  }
  // The commanded and the estimated velocity of the torso in I, m/s.
  velocity(k, which, out) {
    const o = k * 6 + (which === 'estimated' ? 3 : 0);
    return out.set(this.velocities[o], this.velocities[o + 1], this.velocities[o + 2]);
  }
  torsoPosition(k) {
    const o = k * this.numBodies * 7;
    return new THREE.Vector3(this.bodyPoses[o], this.bodyPoses[o + 1], this.bodyPoses[o + 2]);
  }
  torsoBounds() {
    const box = new THREE.Box3();
    for (let k = 0; k < this.count; ++k) box.expandByPoint(this.torsoPosition(k));
    return box;
  }
}

// The frames of a live view (skate view --live): one per Server-Sent Event of /events, each
// {t, body_poses, foot_poses, contacts, velocities, phases, mode, fault} as plain arrays; the
// newest `capacity` are kept. The lookups are Frames's, so the scene draws either.
export class LiveFrames {
  constructor(data, capacity = 3000) {
    this.numBodies = data.bodies.length;
    this.numLegs = data.legs.length;
    this.capacity = capacity;
    this.frames = [];
    this.count = 0;
    this.t0 = 0;
    this.t1 = 0;
  }
  // Appends a frame; false (and nothing kept) when its arrays do not fit the scene.
  push(frame) {
    if (frame.body_poses.length !== 7 * this.numBodies ||
        frame.foot_poses.length !== 7 * this.numLegs ||
        frame.contacts.length !== 7 * this.numLegs || frame.velocities.length !== 6) {
      return false;
    }
    this.frames.push(frame);
    if (this.frames.length > this.capacity) this.frames.shift();
    this.count = this.frames.length;
    this.t0 = this.frames[0].t;
    this.t1 = this.frames[this.count - 1].t;
    return true;
  }
  latest() { return this.frames[this.count - 1]; }
  hasPlan() { return false; }  // the host does not publish its plan
  // The newest frame at or before time t (frames arrive in time order).
  index(t) {
    let lo = 0, hi = this.count - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.frames[mid].t <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  time(k) { return this.frames[k].t; }
  bodyPose(k, b, position, quaternion) {
    const a = this.frames[k].body_poses, o = b * 7;
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  }
  footPose(k, leg, position, quaternion) {
    const a = this.frames[k].foot_poses, o = leg * 7;
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 3], a[o + 4], a[o + 5], a[o + 6]);
  }
  contact(k, leg) {
    const a = this.frames[k].contacts, o = leg * 7;
    return {
      point: new THREE.Vector3(a[o], a[o + 1], a[o + 2]),
      force: new THREE.Vector3(a[o + 3], a[o + 4], a[o + 5]),
      kind: a[o + 6],
    };
  }
  velocity(k, which, out) {
    const a = this.frames[k].velocities, o = which === 'estimated' ? 3 : 0;
    return out.set(a[o], a[o + 1], a[o + 2]);
  }
  torsoPosition(k) {
    const a = this.frames[k].body_poses;
    return new THREE.Vector3(a[0], a[1], a[2]);
  }
}
