// End-to-end test of the viewer page (GET /) in headless Chromium against a
// live terrain-server serving the repository's data/ (demo, jacksboro).
//
//   node viewer.test.mjs [path/to/terrain-server]   (or $TERRAIN_SERVER)
//
// Checks: the page loads with no console errors; hovering the map shows the
// height GET /height gives; a click places a marker (POST /place) at the
// API's height; a drawn profile shows the API's samples (POST /profile) in a
// uPlot chart; walk mode ('2') keeps the camera at height + 2.0 after W; a
// geographic terrain shows lat/lon; without WebGL the page falls back to
// 2-D and walking still works. Screenshots go to $E2E_ARTIFACTS (default
// tests/artifacts/): viewer.png, viewer-nowebgl.png.
//
// Installs what it needs when missing, idempotently: Debian's chromium
// (apt-get install -y chromium) and playwright-core (npm ci here).
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const CHROMIUM = '/usr/bin/chromium';
const artifacts = resolve(process.env.E2E_ARTIFACTS || join(repo, 'tests', 'artifacts'));
const started = Date.now();
const log = (...a) => console.log(`[${((Date.now() - started) / 1000).toFixed(1)}s]`, ...a);

// What to stop on the way out, whatever happens.
const children = { server: null };
function stopChildren() {
  if (children.server && children.server.exitCode === null) children.server.kill('SIGKILL');
  // playwright kills the browsers it launched when this process exits.
}
process.on('exit', stopChildren);

// A hard deadline once everything is installed, so a hung browser never
// blocks ctest (a normal run takes about 15 s; this leaves room for a loaded
// machine).
function armDeadline() {
  const deadline = setTimeout(() => {
    console.error('FAIL: the e2e test did not finish within 120 s');
    process.exit(1);
  }, 120_000);
  deadline.unref();
}

// scripts/test.sh installs Chromium; this covers a ctest run on a machine
// without it (with sudo when not root, as scripts/install-deps.sh does).
function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  const asRoot = process.getuid && process.getuid() === 0;
  const apt = (args) =>
    // sudo resets the environment, so the variable goes through env(1).
    execFileSync(asRoot ? 'env' : 'sudo', [...(asRoot ? [] : ['-n', 'env']), 'DEBIAN_FRONTEND=noninteractive', 'apt-get', ...args], {
      stdio: 'inherit',
    });
  log(`installing chromium (${asRoot ? '' : 'sudo '}apt-get install -y chromium)`);
  try {
    apt(['install', '-y', 'chromium']);
  } catch {
    apt(['update']);
    apt(['install', '-y', 'chromium']);
  }
}

async function loadPlaywright() {
  if (!existsSync(join(here, 'node_modules', 'playwright-core'))) {
    log('installing playwright-core (npm ci)');
    execFileSync('npm', ['ci', '--no-audit', '--no-fund'], { cwd: here, stdio: 'inherit' });
  }
  return import('playwright-core');
}

function startServer() {
  const binary = resolve(process.argv[2] || process.env.TERRAIN_SERVER || join(repo, 'build', 'bin', 'terrain-server'));
  const proc = spawn(binary, ['--host', '127.0.0.1', '--port', '0', '--no-access-log'], {
    stdio: ['ignore', 'pipe', 'inherit'],
    env: { ...process.env, TERRAIN_WEB_DIR: process.env.TERRAIN_WEB_DIR || join(repo, 'web', 'dist') },
  });
  children.server = proc;
  return new Promise((resolvePromise, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('terrain-server printed no "listening on" line in 30 s')), 30_000);
    proc.on('exit', (code) => reject(new Error(`terrain-server exited with ${code} before listening`)));
    proc.stdout.on('data', (chunk) => {
      out += chunk;
      const m = out.match(/listening on (http:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        resolvePromise({ proc, url: m[1] });
      }
    });
  });
}

async function api(url, path, body) {
  const r = await fetch(url + path, body === undefined ? {} : {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  const j = await r.json();
  assert.equal(r.status, 200, `${path}: ${JSON.stringify(j)}`);
  return j;
}

// Console errors and page errors of one page, to be asserted empty.
function watch(page) {
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  return errors;
}

async function openViewer(browser, url, terrain) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = watch(page);
  await page.goto(`${url}/?terrain=${terrain}`);
  await page.waitForFunction(
    (name) => {
      const v = window.__viewer;
      return v && v.state.meta && v.state.meta.name === name && v.state.ready && (v.state.meshReady || !v.view.webgl);
    },
    terrain,
    { timeout: 30_000 },
  );
  return { page, errors };
}

async function mapBox(page) {
  const box = await page.locator('#map').boundingBox();
  assert.ok(box && box.width > 50 && box.height > 50, `the map has a size: ${JSON.stringify(box)}`);
  return box;
}

// Hover at a fraction of the map; returns the readout's (x, z, height).
async function hover(page, box, fx, fz) {
  await page.mouse.move(box.x + fx * box.width, box.y + fz * box.height);
  const readout = page.locator('#readout[data-state="ok"]');
  await readout.waitFor({ timeout: 10_000 });
  // The newest answer: wait until no hover request is pending.
  await page.waitForTimeout(150);
  return {
    x: Number(await readout.getAttribute('data-x')),
    z: Number(await readout.getAttribute('data-z')),
    height: Number(await readout.getAttribute('data-height')),
    text: await readout.textContent(),
  };
}

async function walkCheck(page, url, terrain) {
  await page.locator('#view3d').click();
  await page.keyboard.press('2');
  await page.waitForFunction(() => window.__viewer.camera.settled(), null, { timeout: 10_000 });
  const before = await page.evaluate(() => ({ x: window.__viewer.camera.x, z: window.__viewer.camera.z }));
  await page.keyboard.down('w');
  await page.waitForTimeout(500);
  await page.keyboard.up('w');
  await page.waitForFunction(() => window.__viewer.camera.settled(), null, { timeout: 10_000 });
  const cam = await page.evaluate(() => {
    const c = window.__viewer.camera;
    return { x: c.x, z: c.z, y: c.y, mode: c.mode };
  });
  assert.equal(cam.mode, 'walk');
  assert.ok(cam.x !== before.x || cam.z !== before.z, `W moved the camera: ${JSON.stringify({ before, cam })}`);
  const h = await api(url, `/v1/terrains/${terrain}/height?x=${cam.x}&z=${cam.z}`);
  assert.equal(cam.y, h.height + 2.0, `walk mode camera y ${cam.y} = API height ${h.height} + 2.0`);
  const shown = await page.locator('#camera').getAttribute('data-y');
  assert.equal(Number(shown), cam.y);
  log(`walk: camera at (${cam.x.toFixed(2)}, ${cam.z.toFixed(2)}), y ${cam.y} = ${h.height} + 2.0`);
  return cam;
}

async function main() {
  ensureChromium();
  const { chromium } = await loadPlaywright();
  armDeadline();
  mkdirSync(artifacts, { recursive: true });
  const { proc, url } = await startServer();
  log('server at', url);
  const baseArgs = ['--no-sandbox', '--disable-gpu', '--disable-background-networking'];
  let browser;
  try {
    // Software WebGL (SwiftShader): no GPU, but the 3-D view renders.
    browser = await chromium.launch({ executablePath: CHROMIUM, headless: true,
                                      args: [...baseArgs, '--enable-unsafe-swiftshader'] });
    const { page, errors } = await openViewer(browser, url, 'demo');
    const webgl = await page.evaluate(() => window.__viewer.view.webgl);
    log('page loaded; WebGL:', webgl);
    const box = await mapBox(page);

    // Hover: the readout is the API's height at the readout's (x, z).
    const hv = await hover(page, box, 0.37, 0.41);
    const want = await api(url, `/v1/terrains/demo/height?x=${hv.x}&z=${hv.z}`);
    assert.equal(hv.height, want.height, 'hover height = GET height');
    assert.ok(hv.text.includes(want.height.toFixed(2)), `readout text shows the height: ${hv.text}`);
    log(`hover: (${hv.x.toFixed(2)}, ${hv.z.toFixed(2)}) height ${hv.height}`);

    // Click: a marker at the API's height.
    await page.mouse.click(box.x + 0.6 * box.width, box.y + 0.3 * box.height);
    const marker = page.locator('#markers li.marker').first();
    await marker.waitFor({ timeout: 10_000 });
    const mk = {
      x: Number(await marker.getAttribute('data-x')),
      y: Number(await marker.getAttribute('data-y')),
      z: Number(await marker.getAttribute('data-z')),
    };
    const mh = await api(url, `/v1/terrains/demo/height?x=${mk.x}&z=${mk.z}`);
    assert.equal(mk.y, mh.height, 'marker y = GET height');
    assert.equal(await page.locator('#markers li.marker').count(), 1);
    log(`marker: (${mk.x.toFixed(2)}, ${mk.z.toFixed(2)}) y ${mk.y}`);

    // Drag: a profile, plotted, with exactly the API's samples.
    await page.mouse.move(box.x + 0.15 * box.width, box.y + 0.8 * box.height);
    await page.mouse.down();
    await page.mouse.move(box.x + 0.85 * box.width, box.y + 0.2 * box.height, { steps: 12 });
    await page.mouse.up();
    await page.waitForFunction(() => window.__viewer.state.profile !== null, null, { timeout: 10_000 });
    const profile = await page.evaluate(() => window.__viewer.state.profile);
    const ref = await api(url, '/v1/terrains/demo/profile', { path: profile.path, samples: 256 });
    assert.deepEqual(profile.samples, ref.samples, 'the page shows the API profile');
    assert.ok(ref.samples.length >= 256);
    await page.locator('#profile-chart .uplot canvas').first().waitFor({ timeout: 5_000 });
    assert.equal(Number(await page.locator('#profile-chart').getAttribute('data-samples')), ref.samples.length);
    assert.equal(await page.locator('#markers li.marker').count(), 1, 'a drag places no marker');
    log(`profile: ${ref.samples.length} samples`);

    // The picture: map with marker and profile, the 3-D overview (fly mode).
    await page.mouse.move(box.x + 0.37 * box.width, box.y + 0.41 * box.height);
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(artifacts, 'viewer.png'), fullPage: true });
    log('screenshot:', join(artifacts, 'viewer.png'));

    // Walk mode: camera y = the service's height + 2.0 after W; 3 flies again.
    await walkCheck(page, url, 'demo');
    await page.keyboard.press('3');
    await page.waitForFunction(() => window.__viewer.camera.mode === 'fly');

    // A geographic terrain: the readout has lat/lon, the API's.
    await page.selectOption('#terrain', 'jacksboro');
    await page.waitForFunction(
      () => window.__viewer.state.meta.name === 'jacksboro' && window.__viewer.state.ready &&
        (window.__viewer.state.meshReady || !window.__viewer.view.webgl),
      null, { timeout: 30_000 },
    );
    const jbox = await mapBox(page);
    const jh = await hover(page, jbox, 0.5, 0.5);
    const jwant = await api(url, `/v1/terrains/jacksboro/height?x=${jh.x}&z=${jh.z}`);
    assert.equal(jh.height, jwant.height);
    assert.ok(jh.text.includes(`lat ${jwant.lat.toFixed(6)}`) && jh.text.includes(`lon ${jwant.lon.toFixed(6)}`),
              `lat/lon shown: ${jh.text}`);
    log(`jacksboro hover: ${jh.text}`);

    assert.deepEqual(errors, [], 'no console errors');
    await browser.close();

    // Without WebGL: the 3-D view falls back, walking still follows the ground.
    browser = await chromium.launch({ executablePath: CHROMIUM, headless: true,
                                      args: [...baseArgs, '--disable-webgl', '--disable-3d-apis'] });
    const fb = await openViewer(browser, url, 'demo');
    assert.equal(await fb.page.evaluate(() => window.__viewer.view.webgl), false);
    await fb.page.locator('#view3d .fallback').waitFor({ timeout: 5_000 });
    await walkCheck(fb.page, url, 'demo');
    await fb.page.screenshot({ path: join(artifacts, 'viewer-nowebgl.png'), fullPage: true });
    assert.deepEqual(fb.errors, [], 'no console errors without WebGL');
    log('no-WebGL fallback: ok');
  } finally {
    if (browser) await browser.close().catch(() => {});
    proc.kill('SIGTERM');
  }
  log('PASS');
}

main().then(
  () => process.exit(0),
  (e) => {
    console.error('FAIL:', e && e.stack ? e.stack : e);
    process.exit(1);
  },
);
