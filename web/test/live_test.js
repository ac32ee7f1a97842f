// The browser test of the live view (skate view --live): opens its page over HTTP in Debian's
// headless Chromium (puppeteer-core) while a real-time robot runs, and checks:
//   - the page sets itself up once the first frame arrives, with no console error;
//   - over a window of wall time (--seconds), at least --min-rate distinct robot timestamps a
//     second reach the page (the Server-Sent Events it received), in increasing robot time;
//   - the robot moves on the page: with the fixed camera the torso's pixel centroid moves by
//     the drawn torso's displacement projected through the page's camera, within 5 px, and by
//     more than 10 px;
// and keeps a screenshot. Exit 0 pass, 1 a check failed (each failure printed), 2 bad use.
//
//   - the frames' source is --expect-source (estimate; "ground truth" with skate view --truth),
//     and with --expect-forces N some contact force above N newtons reached the page;
//
// node live_test.js URL [--seconds 4] [--min-rate 20] [--expect-source S] [--expect-forces N]
//      [--screenshot OUT.png]
//      [--chromium /usr/bin/chromium]

'use strict';
const puppeteer = require('puppeteer-core');
const {finishPage, launchBrowser, openPage, pointOnTorso, runTest, torsoPixelsAt,
       torsoShapesCentre} = require('./page_checks.js');

const kTolerancePx = 5;
const kTimeoutMs = 60000;

function parseArgs(argv) {
  const args = {seconds: 4, minRate: 20, screenshot: null, chromium: '/usr/bin/chromium',
                expectForces: 0, expectSource: 'estimate', positional: []};
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--seconds') args.seconds = Number(argv[++i]);
    else if (argv[i] === '--min-rate') args.minRate = Number(argv[++i]);
    else if (argv[i] === '--screenshot') args.screenshot = argv[++i];
    else if (argv[i] === '--chromium') args.chromium = argv[++i];
    else if (argv[i] === '--expect-forces') args.expectForces = Number(argv[++i]);
    else if (argv[i] === '--expect-source') args.expectSource = argv[++i];
    else args.positional.push(argv[i]);
  }
  if (args.positional.length !== 1 || !(args.seconds > 0) || !(args.minRate > 0)) {
    console.error('usage: node live_test.js URL [--seconds S] [--min-rate R] [--screenshot OUT]');
    process.exit(2);
  }
  return args;
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const failures = [];
  const check = (ok, what) => {
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
    if (!ok) failures.push(what);
  };
  const browser = await launchBrowser(puppeteer, args.chromium, kTimeoutMs);
  try {
    const url = `${args.positional[0]}?camera=fixed`;
    const {page, errors, ready} = await openPage(browser, url, kTimeoutMs);
    check(ready, `the page set itself up on its first frame (${url})`);
    if (!ready) return failures.concat(errors);

    const centre = await torsoShapesCentre(page);
    // Pixels, pose and count in one synchronous evaluate: no frame lands in between.
    const measure = async () => {
      const pixels = await torsoPixelsAt(page, null);
      return {pixels, pose: pixels.pose, received: pixels.received};
    };
    // The window is timed by the page's clock between two quick reads (the pixel reads are
    // slow: frames queue while they run and are received after them).
    const start = await measure();
    const quick = () => page.evaluate(() => [performance.now(), window.skateLive.samples.length]);
    const [w0, c0] = await quick();
    await sleep(args.seconds * 1000);
    const [w1, c1] = await quick();
    const end = await measure();
    const wall = (w1 - w0) / 1000;

    // The frames received in the window: distinct robot times, increasing.
    const samples = await page.evaluate((a, b) => window.skateLive.samples.slice(a, b), c0, c1);
    const times = samples.map((s) => s[1]);
    const distinct = new Set(times).size;
    let increasing = true;
    for (let i = 1; i < times.length; ++i) increasing = increasing && times[i] > times[i - 1];
    const rate = distinct / wall;
    const bins = new Map();
    for (const [ms, t] of samples) {
      const bin = Math.floor((ms - samples[0][0]) / 1000);
      if (!bins.has(bin)) bins.set(bin, new Set());
      bins.get(bin).add(t);
    }
    const perSecond = [...bins.values()].map((s) => s.size);
    console.log(`received ${samples.length} frames in ${wall.toFixed(2)} s of wall time, ` +
                `robot time ${times.length ? times[0].toFixed(2) : '-'} -> ` +
                `${times.length ? times[times.length - 1].toFixed(2) : '-'} s; per second: ` +
                `${perSecond.join(' ')}`);
    check(rate >= args.minRate, `${distinct} distinct robot timestamps in ${wall.toFixed(2)} s: ` +
                                `${rate.toFixed(1)} a second (at least ${args.minRate})`);
    check(increasing, 'the robot times arrive in increasing order');

    // The robot moves on the page as the frames say it moved.
    const [p0, p1] = [pointOnTorso(start.pose, centre), pointOnTorso(end.pose, centre)];
    const [q0, q1] = await page.evaluate((a, b) => [window.skateView.project(a),
                                                    window.skateView.project(b)], p0, p1);
    for (const [label, m] of [['start', start], ['end', end]]) {
      check(m.pixels.count >= 100,
            `${label}: ${m.pixels.count} torso-coloured pixels on the canvas (at least 100)`);
    }
    const expected = [q1[0] - q0[0], q1[1] - q0[1]];
    const measured = [end.pixels.centroid[0] - start.pixels.centroid[0],
                      end.pixels.centroid[1] - start.pixels.centroid[1]];
    const error = Math.hypot(measured[0] - expected[0], measured[1] - expected[1]);
    console.log(`the torso moved ${Math.hypot(p1[0] - p0[0], p1[1] - p0[1]).toFixed(3)} m ` +
                `(robot time ${start.pixels.frameTime.toFixed(2)} -> ` +
                `${end.pixels.frameTime.toFixed(2)} s)`);
    check(Math.hypot(measured[0], measured[1]) > 2 * kTolerancePx,
          `the torso's pixel centroid moved ${measured.map((v) => v.toFixed(1))} px ` +
          `(more than ${2 * kTolerancePx} px)`);
    check(error <= kTolerancePx,
          `... as its pose projects (${expected.map((v) => v.toFixed(1))} px): ` +
          `${error.toFixed(2)} px apart (at most ${kTolerancePx})`);
    const live = await page.evaluate(() => ({source: window.skateLive.source,
                                             maxForce: window.skateLive.maxForce}));
    check(live.source === args.expectSource,
          `the frames' source: ${live.source} (expected ${args.expectSource})`);
    if (args.expectForces > 0) {
      check(live.maxForce > args.expectForces,
            `the largest contact force on the page: ${live.maxForce.toFixed(1)} N ` +
            `(above ${args.expectForces})`);
    } else {
      check(live.maxForce === 0, `no contact force without the ground truth (${live.maxForce} N)`);
    }
    await finishPage(page, errors, check, args.screenshot);
  } finally {
    await browser.close();
  }
  return failures;
}

runTest(main, 120);
