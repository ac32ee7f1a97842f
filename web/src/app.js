// The replay page of a Skate run (skate view): a three.js scene of the robot, its skates and the
// world, replayed from window.SKATE_DATA (data.js, written by skate view), and uPlot plots linked
// to the timeline. One classic script (esbuild IIFE): it must run from file://, where Chromium
// allows neither ES modules nor fetch().
//
// Live (data.live, skate view --live): the frames arrive as Server-Sent Events on /events, the
// scene follows the newest one while "play" is on (pause holds it; the timeline scrubs the
// frames kept); no plots.
//
// URL parameters: camera=fixed (a deterministic camera framing the whole run, no animation, the
// torso drawn unlit in its key colour: what the browser tests measure), t=SECONDS (start time),
// speed=X (playback speed), play=0 (start paused).

import * as THREE from 'three';
import {OrbitControls} from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import {Frames, LiveFrames} from './frames.js';
import {buildWorld} from './world.js';
import {buildRobot, kGhostColour} from './robot.js';
import {buildPlots} from './plots.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);  // Skate's frames are z-up

const kTorsoColour = 0xff6a00;  // the key colour the tests segment the torso by
const kBackground = 0xdde4ea;

function main() {
  const data = window.SKATE_DATA;
  const status = document.getElementById('status');
  if (!data) {
    status.textContent = 'data.js is missing or did not load: run skate view on the report again';
    console.error('skate view: window.SKATE_DATA is not defined');
    return;
  }
  if (data.live) {
    startLive(data, status);
    return;
  }
  view(data, new Frames(data), null);
}

// The live view: waits for the first frame, then builds the page around it.
function startLive(data, status) {
  const frames = new LiveFrames(data);
  const samples = [];  // [receive time (ms, performance.now()), frame time (s)]: for the tests
  window.skateLive = {samples, rejected: 0, errors: 0, maxForce: 0, source: ''};
  status.textContent = 'live: waiting for the robot (rt/odom)…';
  let page = null;
  const events = new EventSource('events');
  events.onmessage = (message) => {
    const frame = JSON.parse(message.data);
    if (!frames.push(frame)) {
      ++window.skateLive.rejected;
      console.error(`skate view --live: a frame that does not fit the robot (t = ${frame.t})`);
      return;
    }
    samples.push([performance.now(), frame.t]);
    for (let leg = 0; leg < frames.numLegs; ++leg) {
      const c = frame.contacts.slice(7 * leg + 3, 7 * leg + 6);
      window.skateLive.maxForce = Math.max(window.skateLive.maxForce, Math.hypot(...c));
    }
    window.skateLive.source = frame.source;
    if (samples.length > 20000) samples.splice(0, samples.length - 20000);
    if (!page) page = view(data, frames, {status});
    page.onFrame(frame);
  };
  events.onerror = () => {
    ++window.skateLive.errors;
    status.textContent = 'live: disconnected from skate view --live (retrying)';
  };
}

// The page around `frames` (a Frames, or a LiveFrames with live = {status}).
function view(data, frames, live) {
  const status = document.getElementById('status');
  const params = new URLSearchParams(window.location.search);
  const fixed = params.get('camera') === 'fixed';

  document.getElementById('title').textContent = live
      ? `live — ${data.robot}`
      : `${data.scenario} — ${data.robot} — ${data.pass ? 'pass' : 'FAIL'}`;
  const failed = document.getElementById('failed');
  failed.textContent = (data.failed || []).join('; ');

  // ---- scene ----
  const viewport = document.getElementById('scene');
  const renderer = new THREE.WebGLRenderer({antialias: !fixed, preserveDrawingBuffer: true});
  renderer.setPixelRatio(fixed ? 1 : window.devicePixelRatio);
  renderer.setSize(viewport.clientWidth, viewport.clientHeight);
  viewport.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(kBackground);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, -4, 8);
  scene.add(sun);

  // Live: the first frame's torso and 2 m around it (where the robot will be is not known).
  const bounds = live ? new THREE.Box3().setFromCenterAndSize(
                            frames.torsoPosition(0), new THREE.Vector3(4, 4, 0))
                      : frames.torsoBounds();
  const world = buildWorld(data.world, bounds);
  scene.add(world);
  const robot = buildRobot(data, {torsoColour: kTorsoColour, unlitTorso: fixed});
  scene.add(robot.group);

  const aspect = viewport.clientWidth / viewport.clientHeight;
  const camera = new THREE.PerspectiveCamera(fixed ? 10 : 40, aspect, 0.05, 500);
  const controls = new OrbitControls(camera, renderer.domElement);
  if (fixed) {
    // Frames the whole torso path from high above and to the side, with a long lens (little
    // perspective: a shape's pixels move as its centre does): depends on the data only.
    const centre = bounds.min.clone().add(bounds.max).multiplyScalar(0.5);
    const halfWidth = 1.0 + 0.5 * Math.max(bounds.max.x - bounds.min.x,
                                           (bounds.max.y - bounds.min.y) * aspect);
    const halfAngle = Math.atan(Math.tan(THREE.MathUtils.degToRad(5)) * aspect);
    const distance = halfWidth / Math.tan(halfAngle);
    const direction = new THREE.Vector3(0, -0.6, 1).normalize();
    camera.position.copy(centre).addScaledVector(direction, distance);
    controls.target.copy(centre);
    controls.enabled = false;
  } else {
    const p0 = frames.torsoPosition(0);
    camera.position.set(p0.x - 1.2, p0.y - 2.2, p0.z + 1.0);
    controls.target.copy(p0);
  }
  controls.update();

  // ---- timeline ----
  const slider = document.getElementById('time');
  slider.min = frames.t0;
  slider.max = frames.t1;
  slider.step = 1 / data.rate_hz;
  const timeLabel = document.getElementById('time_label');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const followBox = document.getElementById('follow');
  const forcesBox = document.getElementById('forces');
  const velocitiesBox = document.getElementById('velocities');
  const planBox = document.getElementById('plan');
  // The fixed camera measures the torso's pixels: no ghost over it unless asked for.
  planBox.checked = frames.hasPlan() && !fixed;
  document.getElementById('plan_label').hidden = !frames.hasPlan();
  let time = Number(params.get('t') || frames.t0);
  let playing = !fixed && params.get('play') !== '0';
  if (params.get('speed')) speedSelect.value = params.get('speed');
  followBox.checked = !fixed;

  const plots = live ? {setCursor: () => {}, resize: () => {}, summary: []}
                     : buildPlots(uPlot, data, frames, document.getElementById('plots'),
                                  (t) => setTime(t));
  let lastTorso = null;

  let drawnK = 0;  // the frame on the canvas (live frames are drawn once per animation frame)
  function draw() {
    const k = frames.index(time);
    drawnK = k;
    robot.pose(frames, k, forcesBox.checked, velocitiesBox.checked, planBox.checked);
    const torso = frames.torsoPosition(k);
    if (followBox.checked && lastTorso) {
      // The camera keeps its offset from the torso; orbiting still works around it.
      const delta = torso.clone().sub(lastTorso);
      camera.position.add(delta);
      controls.target.add(delta);
    }
    lastTorso = torso;
    controls.update();
    renderer.render(scene, camera);
    slider.value = time;
    timeLabel.textContent = `t = ${frames.time(k).toFixed(2)} s`;
    plots.setCursor(time);
  }
  function setTime(t) {
    time = Math.min(frames.t1, Math.max(frames.t0, t));
    draw();
  }
  slider.addEventListener('input', () => setTime(Number(slider.value)));
  playButton.addEventListener('click', () => {
    playing = !playing;
    if (live && playing) setTime(frames.t1);  // back to the newest frame
    else if (playing && time >= frames.t1) time = frames.t0;
    playButton.textContent = playing ? 'pause' : 'play';
  });
  playButton.textContent = playing ? 'pause' : 'play';
  forcesBox.addEventListener('change', draw);
  velocitiesBox.addEventListener('change', draw);
  planBox.addEventListener('change', draw);
  controls.addEventListener('change', () => renderer.render(scene, camera));
  window.addEventListener('resize', () => {
    renderer.setSize(viewport.clientWidth, viewport.clientHeight);
    camera.aspect = viewport.clientWidth / viewport.clientHeight;
    camera.updateProjectionMatrix();
    plots.resize();
    draw();
  });

  // Live: every frame moves the timeline's end; while playing the scene shows the newest.
  let framesPerSecond = 0, windowStart = performance.now(), inWindow = 0, drawPending = false;
  function onFrame(frame) {
    slider.min = frames.t0;
    slider.max = frames.t1;
    ++inWindow;
    const now = performance.now();
    if (now - windowStart >= 1000) {
      framesPerSecond = inWindow * 1000 / (now - windowStart);
      windowStart = now;
      inWindow = 0;
    }
    // Drawn at the display's pace, not the stream's: a slow machine skips frames, not falls
    // behind.
    if (playing && !drawPending) {
      drawPending = true;
      requestAnimationFrame(() => {
        drawPending = false;
        if (playing) setTime(frames.t1);
      });
    }
    status.textContent = `live (${frame.source}): t = ${frame.t.toFixed(2)} s, ` +
        `${framesPerSecond.toFixed(0)} ` +
        `frames/s, mode ${frame.mode}, legs ${frame.phases.join(' ')}` +
        (frame.fault ? `, FAULT: ${frame.fault}` : '');
  }

  let last = null;
  function tick(now) {
    if (playing && last !== null) {
      time += ((now - last) / 1000) * Number(speedSelect.value);
      if (time >= frames.t1) {
        time = frames.t1;
        playing = false;
        playButton.textContent = 'play';
      }
      draw();
    }
    last = now;
    requestAnimationFrame(tick);
  }
  if (live) {
    playing = params.get('play') !== '0';
    playButton.textContent = playing ? 'pause' : 'play';
    setTime(frames.t1);
  } else {
    setTime(time);
    if (!fixed) requestAnimationFrame(tick);
  }

  // What the tests (and a curious user's console) read back.
  window.skateView = {
    setTime,
    time: () => time,
    // Pixel coordinates (CSS px from the canvas's top left) of a point in I.
    project: (p) => {
      const v = new THREE.Vector3(p[0], p[1], p[2]).project(camera);
      const c = renderer.domElement;
      return [(v.x + 1) / 2 * c.clientWidth, (1 - v.y) / 2 * c.clientHeight];
    },
    frameTime: () => frames.time(drawnK),
    // The torso's pose in the frame drawn: p (m, in I) and q = [w, x, y, z].
    torsoPose: () => {
      const p = new THREE.Vector3(), q = new THREE.Quaternion();
      frames.bodyPose(drawnK, 0, p, q);
      return {p: p.toArray(), q: [q.w, q.x, q.y, q.z]};
    },
    // What the scene holds, for the tests: the skates' primitive kinds, the contact kinds of
    // every frame (frames.js), and each world box with the pixels it covers when drawn alone
    // in a key colour over the scene as it is (occlusion by the robot included).
    facts: () => {
      const skateKinds = [...new Set(data.legs.flatMap((l) => l.shapes.map((s) => s.kind)))];
      const contactKinds = new Set();
      for (let k = 0; k < frames.count; ++k) {
        for (let leg = 0; leg < frames.numLegs; ++leg) contactKinds.add(frames.contact(k, leg).kind);
      }
      const boxes = world.children.filter((m) => m.name === 'box').map((box) => {
        const original = box.material;
        box.material = new THREE.MeshBasicMaterial({color: 0x00ff00});
        renderer.render(scene, camera);
        const gl = renderer.getContext();
        const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
        const pixels = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        let visiblePixels = 0;
        for (let o = 0; o < pixels.length; o += 4) {
          if (pixels[o] < 10 && pixels[o + 1] > 245 && pixels[o + 2] < 10) ++visiblePixels;
        }
        box.material = original;
        renderer.render(scene, camera);
        return {centre: box.position.toArray(), visiblePixels};
      });
      // The plan at the frame drawn: the ghost torso's distance from the torso, and each leg's
      // planned contact point's from its drawn contact point where both are on the ground
      // (planned stance, touching).
      let plan = null;
      if (frames.hasPlan()) {
        const k = frames.index(time);
        const pp = new THREE.Vector3(), pq = new THREE.Quaternion();
        frames.planPose(k, pp, pq);
        const stance = [];
        for (let leg = 0; leg < frames.numLegs; ++leg) {
          const f = frames.foothold(k, leg), c = frames.contact(k, leg);
          if (f.phase === 0 && c.kind > 0) stance.push(f.point.distanceTo(c.point));
        }
        plan = {torsoOffset: pp.distanceTo(frames.torsoPosition(k)), stanceFootholdErrors: stance,
                ghostVisible: robot.ghost.visible};
      }
      const meshes = data.shapes.filter((sh) => sh.kind === 'mesh').map((sh) => sh.link);
      return {skateKinds, contactKinds: [...contactKinds].sort(), boxes, plan, meshes,
              skipped: data.skipped || []};
    },
    torsoColour: kTorsoColour,
    ghostColour: kGhostColour,
    showPlan: (on) => { planBox.checked = on; draw(); },
    background: kBackground,
    canvas: renderer.domElement,
    // The canvas as drawn: {width, height, data (RGBA bytes, rows from the top)}.
    readPixels: () => {
      const source = renderer.domElement;
      const copy = document.createElement('canvas');
      copy.width = source.width;
      copy.height = source.height;
      const context = copy.getContext('2d');
      context.drawImage(source, 0, 0);
      return context.getImageData(0, 0, copy.width, copy.height);
    },
    plots: plots.summary,
    frameCount: frames.count,
  };
  // No silent omission: what of the URDF's geometry is not drawn, and why.
  const skipped = data.skipped || [];
  if (!live) status.textContent = skipped.length ? `not drawn: ${skipped.join('; ')}` : '';
  document.body.dataset.ready = '1';
  return {onFrame};
}

window.addEventListener('DOMContentLoaded', () => {
  try {
    main();
  } catch (e) {
    console.error('skate view: ' + (e && e.stack ? e.stack : e));
    const status = document.getElementById('status');
    if (status) status.textContent = 'error: ' + e;
  }
});

