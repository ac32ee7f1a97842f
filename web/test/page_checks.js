// What the browser tests (replay_test.js, live_test.js) measure on a Skate page.

'use strict';

// p + R(q) c: a point c fixed in the torso (B) in I, for the pose (p, q = [w, x, y, z]).
function pointOnTorso(pose, c) {
  const [w, x, y, z] = pose.q;
  const n = Math.hypot(w, x, y, z);
  const [qw, qx, qy, qz] = [w / n, x / n, y / n, z / n];
  // v' = v + 2 q_v x (q_v x v + w v)
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]];
  const qv = [qx, qy, qz];
  const t = cross(qv, c).map((v, i) => v + qw * c[i]);
  const u = cross(qv, t);
  return [0, 1, 2].map((i) => pose.p[i] + c[i] + 2 * u[i]);
}

// In the page: the pixels of the torso's key colour in the WebGL canvas after moving the
// timeline slider to t (as a user drags it; t null: as the page shows it now): their count,
// centroid and bounding box, the non-background pixels, the time and torso pose of the frame
// drawn (and, live, how many frames the page has received).
async function torsoPixelsAt(page, t) {
  return page.evaluate((time) => {
    if (time !== null) {
      const slider = document.getElementById('time');
      slider.value = String(time);
      slider.dispatchEvent(new Event('input'));
    }
    const view = window.skateView;
    const canvas = view.readPixels();
    const pixels = canvas.data;
    const key = [(view.torsoColour >> 16) & 255, (view.torsoColour >> 8) & 255,
                 view.torsoColour & 255];
    const background = [(view.background >> 16) & 255, (view.background >> 8) & 255,
                        view.background & 255];
    let n = 0, sx = 0, sy = 0, minX = Infinity, minY = Infinity, maxX = -1, maxY = -1;
    let nonBackground = 0;
    for (let y = 0; y < canvas.height; ++y) {
      for (let x = 0; x < canvas.width; ++x) {
        const o = (y * canvas.width + x) * 4;
        const d = Math.abs(pixels[o] - key[0]) + Math.abs(pixels[o + 1] - key[1]) +
                  Math.abs(pixels[o + 2] - key[2]);
        const b = Math.abs(pixels[o] - background[0]) + Math.abs(pixels[o + 1] - background[1]) +
                  Math.abs(pixels[o + 2] - background[2]);
        if (b > 12) ++nonBackground;
        if (d > 12) continue;
        ++n; sx += x; sy += y;
        minX = Math.min(minX, x); maxX = Math.max(maxX, x);
        minY = Math.min(minY, y); maxY = Math.max(maxY, y);
      }
    }
    return {count: n, centroid: [sx / n, sy / n], box: [minX, minY, maxX, maxY], nonBackground,
            frameTime: view.frameTime(), pose: view.torsoPose(), width: canvas.width,
            height: canvas.height, received: window.skateLive ? window.skateLive.samples.length : 0};
  }, t);
}

// The centre of the torso's drawn shapes in B (the URDF's torso box sits above the base
// frame's origin): the point whose projection the torso's pixels centre on.
async function torsoShapesCentre(page) {
  return page.evaluate(() => {
    const shapes = window.SKATE_DATA.shapes.filter((s) => s.body === 0);
    return [0, 1, 2].map((i) => shapes.reduce((sum, s) => sum + s.p[i], 0) /
                                Math.max(1, shapes.length));
  });
}

// In the page: how many canvas pixels are within 12 (summed over RGB) of `colour` (0xRRGGBB).
async function colourPixels(page, colour) {
  return page.evaluate((c) => {
    const pixels = window.skateView.readPixels().data;
    const key = [(c >> 16) & 255, (c >> 8) & 255, c & 255];
    let n = 0;
    for (let o = 0; o < pixels.length; o += 4) {
      const d = Math.abs(pixels[o] - key[0]) + Math.abs(pixels[o + 1] - key[1]) +
                Math.abs(pixels[o + 2] - key[2]);
      if (d <= 12) ++n;
    }
    return n;
  }, colour);
}

// Debian's Chromium, headless, WebGL 2 in software (SwiftShader); file:// pages may read files.
async function launchBrowser(puppeteer, chromium, timeoutMs) {
  return puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu-sandbox', '--use-angle=swiftshader',
           '--enable-unsafe-swiftshader', '--allow-file-access-from-files'],
    timeout: timeoutMs,
  });
}

// A 1200 x 1000 page at `url`, its console errors and uncaught exceptions collected into
// `errors`, waited on until it set itself up (or said error): {page, errors, ready}.
async function openPage(browser, url, timeoutMs) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.setViewport({width: 1200, height: 1000, deviceScaleFactor: 1});
  await page.goto(url, {waitUntil: 'load', timeout: timeoutMs});
  await page.waitForFunction(() => document.body.dataset.ready === '1' || !!document
      .getElementById('status').textContent.startsWith('error'), {timeout: timeoutMs});
  const ready = await page.evaluate(() => document.body.dataset.ready === '1');
  return {page, errors, ready};
}

// The last checks of a page: no console error, then the screenshot kept when asked for.
async function finishPage(page, errors, check, screenshot) {
  check(errors.length === 0, `no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
  if (screenshot) {
    await page.screenshot({path: screenshot, fullPage: true});
    console.log(`screenshot ${screenshot}`);
  }
}

// Runs a test's main() (resolving to its list of failures) under a watchdog: exit 0 when none
// failed, 1 otherwise or on an exception or when it outlives `seconds`.
function runTest(main, seconds) {
  const watchdog = setTimeout(() => {
    console.error(`FAIL the test did not finish in ${seconds} s`);
    process.exit(1);
  }, seconds * 1000);
  main().then((failures) => {
    clearTimeout(watchdog);
    console.log(failures.length ? `${failures.length} check(s) failed` : 'all checks passed');
    process.exit(failures.length ? 1 : 0);
  }).catch((e) => {
    clearTimeout(watchdog);
    console.error('FAIL ' + (e && e.stack ? e.stack : e));
    process.exit(1);
  });
}

module.exports = {colourPixels, finishPage, launchBrowser, openPage, pointOnTorso, runTest, torsoPixelsAt,
                  torsoShapesCentre};
