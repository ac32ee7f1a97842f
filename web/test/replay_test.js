// The browser test of a replay page (skate view): opens REPLAY/index.html from file:// in
// Debian's headless Chromium (puppeteer-core; it never downloads a browser) and checks:
//   - no console error and no uncaught exception;
//   - the canvas shows the robot: torso-coloured pixels around the torso's projected position;
//   - with the fixed camera, moving the timeline from t = 2 s to t = 8 s moves the torso's pixel
//     centroid by the ground truth's displacement (read here from ground_truth.csv, not from the
//     page's data) projected through the page's camera, within 5 px;
//   - every plot has data;
//   - per kind of run (--expect): wheels (wheel contacts), ramp (the world's boxes drawn),
//     point-feet (the skates are spheres, foot contacts);
// and keeps a screenshot. Exit 0 pass, 1 a check failed (each failure printed), 2 bad use.
//
//   - with --meshes N: N of the URDF's shapes are meshes (STL, COLLADA) and none was skipped;
//
// node replay_test.js REPLAY_DIR GROUND_TRUTH_CSV --expect wheels|ramp|point-feet
//      [--meshes N] [--screenshot OUT.png] [--chromium /usr/bin/chromium]

'use strict';
const fs = require('fs');
const path = require('path');
const puppeteer = require('puppeteer-core');
const {colourPixels, finishPage, launchBrowser, openPage, pointOnTorso, runTest, torsoPixelsAt,
       torsoShapesCentre} = require('./page_checks.js');

const kTolerancePx = 5;
const kTimeoutMs = 60000;

function parseArgs(argv) {
  const args = {expect: null, screenshot: null, chromium: '/usr/bin/chromium', meshes: 0,
                positional: []};
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--expect') args.expect = argv[++i];
    else if (argv[i] === '--meshes') args.meshes = Number(argv[++i]);
    else if (argv[i] === '--screenshot') args.screenshot = argv[++i];
    else if (argv[i] === '--chromium') args.chromium = argv[++i];
    else args.positional.push(argv[i]);
  }
  if (args.positional.length !== 2 || !['wheels', 'ramp', 'point-feet'].includes(args.expect)) {
    console.error('usage: node replay_test.js REPLAY_DIR GROUND_TRUTH_CSV ' +
                  '--expect wheels|ramp|point-feet [--screenshot OUT.png]');
    process.exit(2);
  }
  return args;
}

// The torso position p_IB_I of the ground-truth row nearest to each time.
function groundTruthAt(file, times) {
  const lines = fs.readFileSync(file, 'utf8').split('\n');
  const header = lines[0].split(',');
  const col = (name) => {
    const c = header.indexOf(name);
    if (c < 0) throw new Error(`${file}: no column ${name}`);
    return c;
  };
  const ct = col('time');
  const cp = ['p_IB_I_x', 'p_IB_I_y', 'p_IB_I_z'].map(col);
  const cq = ['q_IB_w', 'q_IB_x', 'q_IB_y', 'q_IB_z'].map(col);
  const best = times.map(() => ({dt: Infinity, p: null}));
  for (let i = 1; i < lines.length; ++i) {
    if (!lines[i]) continue;
    const f = lines[i].split(',');
    const t = Number(f[ct]);
    times.forEach((want, k) => {
      const dt = Math.abs(t - want);
      if (dt < best[k].dt) {
        best[k] = {dt, p: cp.map((c) => Number(f[c])), q: cq.map((c) => Number(f[c]))};
      }
    });
  }
  best.forEach((b, k) => {
    if (b.dt > 0.01) throw new Error(`${file}: no row within 10 ms of t = ${times[k]} s`);
  });
  return best;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const [replayDir, groundTruthFile] = args.positional;
  const index = path.resolve(replayDir, 'index.html');
  if (!fs.existsSync(index)) throw new Error(`${index}: missing (run skate view first)`);
  const failures = [];
  const check = (ok, what) => {
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
    if (!ok) failures.push(what);
  };

  const browser = await launchBrowser(puppeteer, args.chromium, kTimeoutMs);
  try {
    const {page, errors, ready} =
        await openPage(browser, `file://${index}?camera=fixed&t=2`, kTimeoutMs);
    check(ready, 'the page set itself up');
    if (!ready) {
      console.log('status: ' + await page.evaluate(
          () => document.getElementById('status').textContent));
      return failures.concat(errors);
    }

    // The robot on the canvas where its torso is.
    const at2 = await torsoPixelsAt(page, 2.0);
    const at8 = await torsoPixelsAt(page, 8.0);
    // The ground truth's torso pose moves the centre of the torso's drawn shapes (the URDF's
    // torso box sits above the base frame's origin); that point is projected.
    const [g2, g8] = groundTruthAt(groundTruthFile, [at2.frameTime, at8.frameTime]);
    const centre = await torsoShapesCentre(page);
    const [p2, p8] = [pointOnTorso(g2, centre), pointOnTorso(g8, centre)];
    const [q2, q8] = await page.evaluate((a, b) => [window.skateView.project(a),
                                                    window.skateView.project(b)], p2, p8);
    for (const [label, pixels, q] of [['t = 2 s', at2, q2], ['t = 8 s', at8, q8]]) {
      check(pixels.count >= 100,
            `${label}: ${pixels.count} torso-coloured pixels on the canvas (at least 100)`);
      const [x0, y0, x1, y1] = pixels.box;
      const inside = q[0] >= x0 - 10 && q[0] <= x1 + 10 && q[1] >= y0 - 10 && q[1] <= y1 + 10;
      check(inside, `${label}: the torso's projected position (${q[0].toFixed(1)}, ` +
                    `${q[1].toFixed(1)}) px lies on its pixels, box [${pixels.box}]`);
      check(pixels.nonBackground > 0.2 * pixels.width * pixels.height,
            `${label}: the world is drawn (${pixels.nonBackground} non-background pixels)`);
    }
    const expected = [q8[0] - q2[0], q8[1] - q2[1]];
    const measured = [at8.centroid[0] - at2.centroid[0], at8.centroid[1] - at2.centroid[1]];
    const error = Math.hypot(measured[0] - expected[0], measured[1] - expected[1]);
    console.log(`torso moved ${(Math.hypot(p8[0] - p2[0], p8[1] - p2[1])).toFixed(3)} m ` +
                `(ground truth, t = ${at2.frameTime.toFixed(3)} -> ${at8.frameTime.toFixed(3)} s)`);
    check(Math.hypot(expected[0], expected[1]) > 2 * kTolerancePx,
          `the ground truth's displacement projects to ${expected.map((v) => v.toFixed(1))} px ` +
          `(more than ${2 * kTolerancePx} px: the check below can fail)`);
    check(error <= kTolerancePx,
          `the torso's pixel centroid moved ${measured.map((v) => v.toFixed(1))} px, the ground ` +
          `truth projected ${expected.map((v) => v.toFixed(1))} px: ${error.toFixed(2)} px apart ` +
          `(at most ${kTolerancePx})`);

    // Plots.
    const plots = await page.evaluate(() => ({
      summary: window.skateView.plots,
      drawn: document.querySelectorAll('#plots .uplot').length,
    }));
    check(plots.summary.length >= 6 && plots.drawn === plots.summary.length,
          `${plots.drawn} plots drawn of ${plots.summary.length} (at least 6)`);
    for (const p of plots.summary) {
      const empty = p.series.filter((s) => s.finite < 10).map((s) => s.label);
      check(empty.length === 0, `plot "${p.title}": every series has data` +
                                (empty.length ? ` (empty: ${empty.join(', ')})` : ''));
    }

    // The plan's ghosts, switched on at t = 8 s: the planned torso's edges drawn, the ghost
    // within 5 cm of the torso (the plan's offset from the estimate: the tracking error) and,
    // walking, every planned stance contact within 5 cm of the drawn contact point.
    const ghostBefore = await colourPixels(page, await page.evaluate(() => window.skateView.ghostColour));
    await page.evaluate(() => window.skateView.showPlan(true));
    const ghostPixels = await colourPixels(page, await page.evaluate(() => window.skateView.ghostColour));
    check(ghostBefore === 0 && ghostPixels >= 50,
          `the plan's ghost: ${ghostPixels} ghost-coloured pixels when shown (${ghostBefore} hidden)`);
    const plan = (await page.evaluate(() => window.skateView.facts())).plan;
    check(plan !== null && plan.ghostVisible, 'the replay has the plan and draws it');
    if (plan) {
      check(plan.torsoOffset < 0.05,
            `the ghost torso is ${(100 * plan.torsoOffset).toFixed(1)} cm from the torso (at most 5)`);
      // A walking robot's planned footholds are where its feet are put down; a skate's stance
      // reference is the planner's nominal contact, which the rolling wheel leaves (11 cm on
      // the 10 deg ramp): checked for point feet, shown for the others.
      const worst = Math.max(0, ...plan.stanceFootholdErrors);
      const what = `${plan.stanceFootholdErrors.length} planned stance contacts within ` +
                   `${(100 * worst).toFixed(1)} cm of the drawn ones`;
      if (args.expect === 'point-feet') {
        check(plan.stanceFootholdErrors.length > 0 && worst < 0.05, `${what} (at most 5)`);
      } else {
        console.log(`     ${what} (skates: not a bound)`);
      }
    }
    await page.evaluate(() => window.skateView.showPlan(false));

    // What this kind of run must show.
    const facts = await page.evaluate(() => window.skateView.facts());
    if (args.expect === 'wheels') {
      check(facts.skateKinds.includes('wheel'), `the skates have wheels (${facts.skateKinds})`);
      check(facts.contactKinds.includes(1), `wheel contact forces drawn (${facts.contactKinds})`);
    } else if (args.expect === 'ramp') {
      check(facts.boxes.length >= 1, `the world's ${facts.boxes.length} boxes (ramp) drawn`);
      for (const b of facts.boxes) {
        check(b.visiblePixels > 500, `box at (${b.centre.map((v) => v.toFixed(2))}) covers ` +
                                     `${b.visiblePixels} px of the canvas`);
      }
    } else {
      check(facts.skateKinds.length > 0 && facts.skateKinds.every((k) => k === 'sphere'),
            `point feet: the skates are spheres (${facts.skateKinds})`);
      check(facts.contactKinds.includes(3), `foot contact forces drawn (${facts.contactKinds})`);
    }
    check(facts.meshes.length === args.meshes,
          `${facts.meshes.length} mesh shapes drawn (${facts.meshes.join(', ')}), expected ` +
          `${args.meshes}`);
    check(facts.skipped.length === 0,
          `no URDF geometry skipped${facts.skipped.length ? ': ' + facts.skipped.join('; ') : ''}`);
    await finishPage(page, errors, check, args.screenshot);
  } finally {
    await browser.close();
  }
  return failures;
}

runTest(main, 150);
