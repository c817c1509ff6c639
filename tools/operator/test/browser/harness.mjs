// The browser tests' harness: the real robot program (teleop_onboard --robot sim
// --operator-page) on ephemeral 127.0.0.1 ports with its own key, certificate and output
// directory; Debian's Chromium through puppeteer-core (headless, the self-signed certificate
// accepted, a fresh profile); Meta's WebXR emulation runtime (iwer) installed into a page
// before its scripts run; a scripted standard-mapping gamepad; and the robot's tick log
// (host_sim/tick_log.cpp's columns), read whole after the run or by its tail while it runs.
//
// Environment (CTest sets all three: tests/operator/CMakeLists.txt):
//   TELEOP_ONBOARD_EXE  the teleop_onboard binary; without it the browser tests are skipped
//   TELEOP_SOURCE_DIR   the repository (default: this file's)
//   CHROMIUM            the browser (default /usr/bin/chromium)
//   TELEOP_SCREENSHOT_DIR  where the screenshots go (default: the test's temporary directory)
//
// Every wait is on a condition (the page's debug hook, its visible text, the robot's log)
// with a bound; nothing asserts on the wall clock.

import assert from 'node:assert/strict';
import { after, before } from 'node:test';
import { spawn, execFileSync } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { closeSync, existsSync, fstatSync, mkdirSync, mkdtempSync, openSync, readFileSync,
         readSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
export const OPERATOR_DIR = path.resolve(here, '..', '..');
export const SOURCE_DIR = process.env.TELEOP_SOURCE_DIR || path.resolve(OPERATOR_DIR, '..', '..');
export const ONBOARD_EXE = process.env.TELEOP_ONBOARD_EXE || '';
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/** node:test's `skip` option for the browser tests: a reason, or false when they run. */
export const SKIP = ONBOARD_EXE === ''
  ? 'TELEOP_ONBOARD_EXE is not set (ctest -R OperatorPage.Browser sets it)'
  : false;

/**
 * The robot's parameters for the runs that engage arms. The core pauses every arm when no
 * packet came for input_timeout_s (default 0.1 s), and a packet gap that long is not rare
 * here: iwer's layer is rendered by three.js on Chromium's software rasterizer and the page
 * sends one packet per XR frame, 10 to 60 a second on a loaded two-core machine; and with
 * other builds and tests on the same two cores even the desktop page's 90 Hz timer, or the
 * robot's page server, is sometimes held up longer. These runs give the link 1 s (the
 * parameter's bound); link_timeout.test.mjs keeps the default and checks it.
 */
export const PATIENT_LINK_PARAMS = Object.freeze(['input_timeout_s=1']);

/** Bounds of the waits [ms]: generous, the machine may be loaded; a pass never waits them. */
export const PAGE_TIMEOUT_MS = 20000;
export const ROBOT_START_TIMEOUT_MS = 15000;
export const ROBOT_STOP_TIMEOUT_MS = 30000;

const LAUNCH_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                     '--disable-background-networking', '--disable-component-update',
                     '--disable-sync',
                     // WebGL (three.js, the headset's view) on the software rasterizer, which
                     // Chromium no longer falls back to by itself.
                     '--enable-unsafe-swiftshader'];

/** A temporary directory removed by the returned cleanup. */
export function tempDir(prefix) {
  const dir = mkdtempSync(path.join(tmpdir(), prefix));
  return { dir, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

/** Where a test's screenshots go (created). */
export function screenshotDir(fallback) {
  const dir = process.env.TELEOP_SCREENSHOT_DIR || fallback;
  mkdirSync(dir, { recursive: true });
  return dir;
}

// ---- the robot ----

/** A random key other than `keyHex` (never all zeros): one the page takes, the robot does not. */
export function otherKeyHex(keyHex) {
  for (;;) {
    const k = randomBytes(32).toString('hex');
    if (k !== keyHex && /[^0]/.test(k)) {
      return k;
    }
  }
}

/**
 * Starts teleop_onboard with the simulated robot in `scene`, its link on UDP 127.0.0.1:0 and
 * the page on 127.0.0.1:0, for at most `seconds`, with `params` (--param NAME=VALUE each).
 * Resolves when it has printed both addresses: {url, keyHex, dir, outDir, lines, stop(),
 * dispose(), tailRows(), waitForRows(what, pred)}.
 */
export async function startRobot({ scene, seconds, params = [] }) {
  const tmp = tempDir('teleop-browser-');
  const keyFile = path.join(tmp.dir, 'link.key');
  const certFile = path.join(tmp.dir, 'page.crt');
  const certKeyFile = path.join(tmp.dir, 'page.key');
  const keygen = path.join(SOURCE_DIR, 'tools', 'keygen');
  execFileSync(keygen, [keyFile], { stdio: 'ignore' });
  execFileSync(keygen, ['--tls', '127.0.0.1', certFile, certKeyFile], { stdio: 'ignore' });
  const keyHex = readFileSync(keyFile, 'utf8').trim();
  const outDir = path.join(tmp.dir, 'out');
  const args = ['--key', keyFile, '--robot', 'sim', '--scene', scene, '--listen', '127.0.0.1:0',
                '--operator-page', '--tls-cert', certFile, '--tls-key', certKeyFile,
                '--page-listen', '127.0.0.1:0', '--page-dir', OPERATOR_DIR,
                '--seconds', String(seconds), '--out', outDir,
                ...params.flatMap((p) => ['--param', p])];
  const proc = spawn(ONBOARD_EXE, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  const lines = [];
  let stderr = '';
  const exited = new Promise((resolve) => {
    proc.on('exit', (code, signal) => resolve({ code, signal }));
    proc.on('error', (e) => resolve({ code: null, signal: null, error: e.message }));
  });
  let exit = null;
  exited.then((e) => { exit = e; });
  const addresses = new Promise((resolve, reject) => {
    let url = null;
    let buf = '';
    proc.stdout.on('data', (chunk) => {
      buf += chunk.toString();
      for (let nl = buf.indexOf('\n'); nl >= 0; nl = buf.indexOf('\n')) {
        const line = buf.slice(0, nl);
        buf = buf.slice(nl + 1);
        lines.push(line);
        const page = /operator page on (https:\/\/127\.0\.0\.1:\d+\/)/.exec(line);
        if (page) {
          url = page[1];
        }
        if (url && /listening on 127\.0\.0\.1:\d+/.test(line)) {
          resolve(url);
        }
      }
    });
    proc.stderr.on('data', (chunk) => { stderr += chunk.toString(); });
    exited.then((e) => reject(new Error(`${ONBOARD_EXE} ended (${e.error ?? e.code ?? e.signal}) ` +
                                        `before listening: ${stderr}${lines.join('\n')}`)));
  });
  let url;
  try {
    url = await withTimeout(addresses, ROBOT_START_TIMEOUT_MS, 'teleop_onboard to listen');
  } catch (e) {
    if (exit === null) {
      proc.kill('SIGKILL');
      await exited;
    }
    tmp.remove();
    throw e;
  }
  const logFile = path.join(outDir, 'log.csv');
  const robot = {
    url,
    keyHex,
    dir: tmp.dir,
    outDir,
    lines,
    /** Ends the run (SIGINT: e-stop, the base stopped, outputs written): {code, measures, log}. */
    async stop() {
      if (exit === null) {
        proc.kill('SIGINT');
      }
      const e = await withTimeout(exited, ROBOT_STOP_TIMEOUT_MS, 'teleop_onboard to exit');
      return { code: e.code, signal: e.signal, stderr, measures: readMeasures(outDir),
               log: readTickLog(logFile) };
    },
    /** Kills a run still going (the after() hook) and removes its files. */
    async dispose() {
      if (exit === null) {
        proc.kill('SIGKILL');
        await exited;
      }
      tmp.remove();
    },
    /** The last complete rows of the log as it is being written (the writer buffers a few). */
    tailRows(bytes = 64 * 1024) {
      return existsSync(logFile) ? readTail(logFile, bytes) : [];
    },
    /** Polls the log's tail until pred(rows) holds; resolves to those rows. */
    async waitForRows(what, pred, timeoutMs = PAGE_TIMEOUT_MS) {
      return pollUntil(what, () => {
        const rows = robot.tailRows();
        return rows.length > 0 && pred(rows) ? rows : null;
      }, timeoutMs);
    },
  };
  return robot;
}

/**
 * One robot and one browser for all the tests of a file: registers the file's before() and
 * after() hooks (nothing is started when the suite is skipped) and returns {robot, chrome},
 * filled in by before().
 */
export function robotAndBrowser(robotOptions, browserOptions = {}) {
  const rig = { robot: null, chrome: null };
  before(async () => {
    if (SKIP) return;
    rig.robot = await startRobot(robotOptions);
    rig.chrome = await launchBrowser(browserOptions);
  });
  after(async () => {
    await rig.chrome?.close();
    await rig.robot?.dispose();
  });
  return rig;
}

/** Resolves to fn()'s first non-null value, tried every 25 ms for at most timeoutMs. */
export async function pollUntil(what, fn, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const v = await fn();
    if (v !== null && v !== undefined && v !== false) {
      return v;
    }
    if (Date.now() > deadline) {
      throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    }
    await new Promise((r) => { setTimeout(r, 25); });
  }
}

function withTimeout(promise, ms, what) {
  let timer;
  const t = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`timed out after ${ms} ms waiting for ${what}`)), ms);
  });
  return Promise.race([promise, t]).finally(() => clearTimeout(timer));
}

export function readMeasures(outDir) {
  return JSON.parse(readFileSync(path.join(outDir, 'measures.json'), 'utf8'));
}

// ---- the tick log ----

const headers = new Map();  // log file -> its columns

function parseRows(text, columns) {
  const rows = [];
  for (const line of text.split('\n')) {
    const cells = line.split(',');
    if (cells.length !== columns.length) {
      continue;  // a partial line at either end of a tail
    }
    const row = { raw: cells };
    columns.forEach((c, i) => { row[c] = Number(cells[i]); });
    // Nanosecond stamps keep their digits: only their changes matter.
    row.input_rx = cells[columns.indexOf('input_rx_ns')];
    rows.push(row);
  }
  return rows;
}

function logColumns(logFile) {
  if (!headers.has(logFile)) {
    const fd = openSync(logFile, 'r');
    const buf = Buffer.alloc(4096);
    const n = readSync(fd, buf, 0, buf.length, 0);
    closeSync(fd);
    const text = buf.subarray(0, n).toString('utf8');
    if (!text.includes('\n')) {
      return null;  // not even the header is out yet
    }
    headers.set(logFile, text.slice(0, text.indexOf('\n')).split(','));
  }
  return headers.get(logFile);
}

/** The whole log: an array of rows, each column by name (numbers), plus input_rx (text). */
export function readTickLog(logFile) {
  const text = readFileSync(logFile, 'utf8');
  const nl = text.indexOf('\n');
  const columns = text.slice(0, nl).split(',');
  return parseRows(text.slice(nl + 1), columns);
}

function readTail(logFile, bytes) {
  const fd = openSync(logFile, 'r');
  try {
    const size = fstatSync(fd).size;
    if (size === 0) {
      return [];
    }
    const columns = logColumns(logFile);
    if (columns === null) {
      return [];
    }
    const start = Math.max(0, size - bytes);
    const buf = Buffer.alloc(size - start);
    const n = readSync(fd, buf, 0, buf.length, start);
    let text = buf.subarray(0, n).toString('utf8');
    text = text.slice(0, text.lastIndexOf('\n'));  // only complete lines
    if (start > 0) {
      text = text.slice(text.indexOf('\n') + 1);
    }
    return parseRows(text, columns).filter((r) => Number.isInteger(r.tick) &&
                                                 r.raw[0] !== 'tick');
  } finally {
    closeSync(fd);
  }
}

export const ARM_JOINTS = [1, 2, 3, 4, 5, 6, 7];

/** The largest change of one of `side`'s joints between two rows [rad]. */
export function jointChange(a, b, side) {
  return Math.max(...ARM_JOINTS.map((j) => Math.abs(b[`${side}_q${j}`] - a[`${side}_q${j}`])));
}

export function baseCommandZero(r) {
  return r.base_vx === 0 && r.base_vy === 0 && r.base_wz === 0;
}

/** The link timeout of a run in ticks, as the core computes it from measures.json's params. */
export function timeoutTicks(measures) {
  const p = measures.params;
  return Math.round(p.input_timeout_s * p.tick_rate_hz);
}

/**
 * Asserts, on the log of a run whose operator went away after the robot's tick `lastSeen`
 * while driving the base, that the base's command went to zero because of the link timeout
 * and no later than it allows: the last packet (the last tick whose input was received
 * anew) found the base driven; every tick after it kept a non-zero command until the first
 * zero one, on which the core reported the input lost, at most `limit` + 1 ticks after the
 * last packet (the core's watchdog: lost once more than `limit` ticks passed without a new
 * sample). Returns {last, stop, ticks} (rows, and the ticks between them).
 */
export function assertStopAfterLastPacket(log, lastSeen, limit) {
  let last = -1;
  for (let i = 1; i < log.length; ++i) {
    if (log[i].input_rx !== log[i - 1].input_rx) last = i;
  }
  assert.ok(last > 0 && log[last].tick >= lastSeen, `the last packet at row ${last}`);
  const stop = log.findIndex((r, i) => i > last && baseCommandZero(r));
  assert.ok(stop > last, 'the base command went to zero');
  const ticks = log[stop].tick - log[last].tick;
  assert.ok(ticks <= limit + 1, `zero ${ticks} ticks after the last packet (limit ${limit})`);
  for (let i = last; i < stop; ++i) {
    assert.ok(log[i].base_vx > 0, `the base driven at tick ${log[i].tick}: ${log[i].base_vx} m/s`);
    assert.equal(log[i].input_lost, 0);
  }
  assert.equal(log[stop].input_lost, 1);
  // Driven, not creeping: the command reached 0.1 m/s within the timeout before the end.
  const recent = log.filter((r) => r.tick > log[last].tick - 2 * limit && r.tick <= log[last].tick);
  assert.ok(Math.max(...recent.map((r) => r.base_vx)) > 0.1, 'the base was driven');
  return { last, stop, ticks };
}

/** How many ticks of the log took a new packet. */
export function freshInputs(log) {
  let n = 0;
  for (let i = 1; i < log.length; ++i) n += log[i].input_rx !== log[i - 1].input_rx ? 1 : 0;
  return n;
}

// ---- the browser ----

/** Chromium, headless, with a fresh profile (removed by close()). */
export async function launchBrowser({ width = 800, height = 600 } = {}) {
  const profile = tempDir('teleop-chromium-');
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    acceptInsecureCerts: true,
    userDataDir: profile.dir,
    defaultViewport: null,
    args: [...LAUNCH_ARGS, `--window-size=${width},${height}`],
  });
  return {
    browser,
    async close() {
      await browser.close();
      profile.remove();
    },
  };
}

const IWER_SOURCE = path.join(OPERATOR_DIR, 'node_modules', 'iwer', 'build', 'iwer.min.js');

// Runs in the page before its scripts (with iwer's UMD bundle before it): the emulated
// headset of `preset` (an iwer device config: metaQuest3, metaQuestPro, metaQuest2 ...) with
// iwer's XRDeviceOptions `options` (fovy [rad] ...), and
// a glide() that moves a controller at a bounded speed, a step each animation frame, so no
// sample jumps (the core takes a jump over 0.1 m for lost tracking), and a count of the
// WebGL contexts the page makes.
function installHeadset(preset, options) {
  const device = new globalThis.IWER.XRDevice(globalThis.IWER[preset], options);
  // Chromium has a navigator.xr of its own (with no device behind it headless).
  device.installRuntime({ forceInstall: true });
  const glide = (hand, target, mps) => new Promise((resolve) => {
    const c = device.controllers[hand];
    let last = performance.now();
    const step = (now) => {
      const dt = Math.min(0.05, Math.max(0, (now - last) / 1000));
      last = now;
      const p = c.position;
      const d = [target[0] - p.x, target[1] - p.y, target[2] - p.z];
      const dist = Math.hypot(...d);
      const k = dist <= mps * dt ? 1 : (mps * dt) / dist;
      p.set(p.x + d[0] * k, p.y + d[1] * k, p.z + d[2] * k);
      if (k === 1) {
        resolve([p.x, p.y, p.z]);
      } else {
        requestAnimationFrame(step);
      }
    };
    requestAnimationFrame(step);
  });
  // The WebGL contexts the page makes: one, the headset view's renderer.
  let contexts = 0;
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function counted(type, ...rest) {
    contexts += String(type).startsWith('webgl') ? 1 : 0;
    return getContext.call(this, type, ...rest);
  };
  Object.defineProperty(globalThis, 'testHeadset', {
    value: Object.freeze({ device, glide, webglContexts: () => contexts }),
  });
}

// Runs in the page before its scripts: navigator.getGamepads() returns one connected
// standard-mapping gamepad whose axes and button values the test sets (testGamepad.set()).
function installGamepad() {
  const state = { axes: [0, 0, 0, 0], buttons: new Array(17).fill(0) };
  const pad = () => ({
    id: 'scripted standard gamepad', index: 0, connected: true, mapping: 'standard',
    timestamp: performance.now(), axes: [...state.axes],
    buttons: state.buttons.map((v) => ({ value: v, pressed: v > 0.5, touched: v > 0 })),
  });
  Object.defineProperty(navigator, 'getGamepads', { value: () => [pad(), null, null, null] });
  Object.defineProperty(globalThis, 'testGamepad', {
    value: Object.freeze({
      set({ axes, buttons }) {
        if (axes) state.axes = [...axes];
        if (buttons) {
          for (const [i, v] of Object.entries(buttons)) state.buttons[Number(i)] = v;
        }
      },
    }),
  });
}

/**
 * A new page at `url` with the key in its fragment. headset: an iwer preset name (the
 * emulated runtime installed first, with headsetOptions) or null (desktop mode); gamepad:
 * the scripted gamepad. The emulated headset renders in software (SwiftShader): its frame
 * rate, hence the page's packet rate, falls with the window's size.
 * The page's errors and failed requests are collected in page.problems.
 */
export async function openPage(browser, url, { keyHex, headset = null, headsetOptions = {},
                                               gamepad = false, viewport = null, before = null }) {
  const page = await browser.newPage();
  page.problems = [];
  page.on('pageerror', (e) => page.problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => page.problems.push(`requestfailed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('console', (m) => {
    if (m.type() === 'error') {
      page.problems.push(`console: ${m.text()}`);
    }
  });
  if (viewport) {
    await page.setViewport(viewport);
  }
  if (headset) {
    await page.evaluateOnNewDocument(
      `${readFileSync(IWER_SOURCE, 'utf8')}\n;(${installHeadset.toString()})(${JSON.stringify(headset)}, ${JSON.stringify(headsetOptions)});`);
  }
  if (gamepad) {
    await page.evaluateOnNewDocument(installGamepad);
  }
  if (before) {
    await page.evaluateOnNewDocument(before);
  }
  await page.goto(`${url}#key=${keyHex}`, { waitUntil: 'load' });
  await page.waitForFunction(() => globalThis.teleopPage !== undefined, { timeout: PAGE_TIMEOUT_MS });
  return page;
}

/**
 * Waits until fn(state, arg) holds for the page's debug-hook state; resolves to that state.
 * On a timeout the error carries what the page showed last.
 */
export async function waitState(page, fn, arg = null, timeout = PAGE_TIMEOUT_MS) {
  try {
    const handle = await page.waitForFunction(
      `(() => { const s = globalThis.teleopPage.state(); return (${fn.toString()})(s, ${JSON.stringify(arg)}) ? s : null; })()`,
      { timeout, polling: 20 });
    return await handle.jsonValue();
  } catch (e) {
    const s = await pageState(page).catch(() => null);
    const brief = s && {
      mode: s.mode, link: s.link, errors: s.errors, controllers: s.controllers,
      input: s.input && { device: s.input.device, hands: s.input.hands },
      status: s.status && { tick: s.status.tick, arms: s.status.arms, inputFlags: s.status.inputFlags,
                            limitsHit: s.status.limitsHit, estop: s.status.estop },
    };
    throw new Error(`${e.message}: waiting for ${fn.toString()} (${JSON.stringify(arg)}); the page: ${JSON.stringify(brief)}`);
  }
}

/** The page's state now. */
export function pageState(page) {
  return page.evaluate(() => globalThis.teleopPage.state());
}

/** The link line's visible text. */
export function linkLine(page) {
  return page.$eval('#link-line', (e) => e.textContent);
}

/** Presses "Enter VR" and waits for the immersive session and the controllers' mapping. */
export async function enterVr(page) {
  await page.waitForSelector('#enter-vr:not([hidden])', { visible: true, timeout: PAGE_TIMEOUT_MS });
  await page.click('#enter-vr');
  return waitState(page, (s) => s.mode === 'immersive-vr' && s.controllers.length === 2 &&
                                s.link.state === 'open' && s.status !== null);
}

// Runs in the page: see grabXrLayer.
const grabInPage = (when, arg) => new Promise((resolve) => {
  let streak = 0;
  let frames = 0;
  const grab = () => {
    const c = document.querySelector('canvas.xr-canvas');
    const full = document.createElement('canvas');
    full.width = c.width;
    full.height = c.height;
    const g = full.getContext('2d', { willReadFrequently: true });
    g.drawImage(c, 0, 0);
    // The panel: the pixels that differ from the room's background (the top-left corner).
    const px = g.getImageData(0, 0, c.width, c.height).data;
    const bg = [px[0], px[1], px[2]];
    let x0 = c.width; let y0 = c.height; let x1 = -1; let y1 = -1;
    for (let y = 0; y < c.height; ++y) {
      for (let x = 0; x < c.width; ++x) {
        const i = 4 * (y * c.width + x);
        if (Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]) > 24) {
          x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
        }
      }
    }
    if (x1 < 0) {
      resolve(null);
      return;
    }
    x0 = Math.max(0, x0 - arg.margin); y0 = Math.max(0, y0 - arg.margin);
    x1 = Math.min(c.width - 1, x1 + arg.margin); y1 = Math.min(c.height - 1, y1 + arg.margin);
    const out = document.createElement('canvas');
    out.width = x1 - x0 + 1;
    out.height = y1 - y0 + 1;
    const o = out.getContext('2d', { willReadFrequently: true });
    o.drawImage(full, x0, y0, out.width, out.height, 0, 0, out.width, out.height);
    const d = o.getImageData(0, 0, out.width, out.height).data;
    const counts = {};
    for (const [name, hex] of Object.entries(arg.colors)) {
      const want = [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16));
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - want[0]) <= arg.tolerance && Math.abs(d[i + 1] - want[1]) <= arg.tolerance &&
            Math.abs(d[i + 2] - want[2]) <= arg.tolerance) {
          ++n;
        }
      }
      counts[name] = n;
    }
    resolve({ url: out.toDataURL('image/png'), width: out.width, height: out.height,
              layer: [c.width, c.height], counts });
  };
  const frame = () => {
    streak = when(globalThis.teleopPage.gui()) ? streak + 1 : 0;
    if (streak >= 3) {
      grab();
    } else if (++frames > arg.maxFrames) {
      resolve({ timeout: true, gui: globalThis.teleopPage.gui() });
    } else {
      requestAnimationFrame(frame);
    }
  };
  requestAnimationFrame(frame);
});

/**
 * The headset's rendered layer (the canvas three.js draws into), copied in an animation
 * frame once `when(teleopPage.gui())` has held in three frames running (the layer shows the
 * panel drawn a frame or two before), cropped to the panel with a margin, written as PNG.
 * Returns the crop's size, the layer's, and for each of `colors` ({name: '#rrggbb'}) how
 * many of the crop's pixels are within `tolerance` of it in every channel.
 */
export async function grabXrLayer(page, file, { when = () => true, colors = {}, tolerance = 40,
                                                margin = 24, maxFrames = 600 } = {}) {
  const shot = await page.evaluate(
    `(${grabInPage.toString()})(${when.toString()}, ${JSON.stringify({ colors, tolerance, margin, maxFrames })})`);
  if (shot === null) {
    throw new Error('the headset layer shows nothing but the room');
  }
  if (shot.timeout) {
    throw new Error(`the panel never showed what was waited for: ${JSON.stringify(shot.gui)}`);
  }
  writeFileSync(file, Buffer.from(shot.url.split(',')[1], 'base64'));
  delete shot.url;
  return shot;
}
