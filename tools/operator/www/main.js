// The operator's page: the key, the operator session and the link to the robot, the input
// (the headset's, once per XR frame, or the desktop rig's at about 90 Hz), the panel, and a
// read-only debug hook (window.teleopPage) for the browser tests. docs/operator.md.

import { HmacAuth, toHex, u64Hex } from './packet.js';
import { OperatorSession, randomSessionId } from './session.js';
import { Link, LinkState, linkUrl } from './link.js';
import { sanitizeInput } from './sanitize.js';
import { forgetKey, keyErrorMessage, loadStoredKey, parseKeyHex, storeKey,
         takeKeyFromLocation } from './key.js';
import { DesktopRig, SEND_HZ, firstStandardGamepad } from './desktop.js';
import { ProfileRegistry } from './devices.js';
import { XrInput, offeredModes } from './xr_input.js';
import { guiModel, DEFAULT_GUI_CONFIG } from './gui_model.js';
import { drawPanel } from './gui.js';

const REGISTRY_URL = '/vendor/registry/';
/** The panel's redraw period in the headset [ms] (its texture upload is not free). */
const XR_PANEL_PERIOD_MS = 33;

const $ = (id) => document.getElementById(id);

/** The robot's parameters the panel prints, from the page's query (?delta_arm_m=0.6 ...). */
function guiConfig(search) {
  const q = new URLSearchParams(search);
  const cfg = {};
  const names = { delta_arm_m: 'deltaArmM', damping_alpha: 'dampingAlpha',
                  proximity_red_m: 'proximityRedM', footprint_m: 'footprintM' };
  for (const [param, field] of Object.entries(names)) {
    const v = Number(q.get(param));
    if (q.has(param) && Number.isFinite(v) && v >= 0 && v < 10) {
      cfg[field] = v;
    }
  }
  return { ...DEFAULT_GUI_CONFIG, ...cfg };
}

const app = {
  mode: 'desktop',
  keyState: 'none',  // 'none' | 'loaded' | 'error'
  keyError: null,
  session: null,
  link: null,
  status: null,
  statusVerdict: null,
  camera: null,      // {bitmap, width, height, counter}
  lastInput: null,
  controllers: [],
  rig: new DesktopRig(),
  xrInput: new XrInput(new ProfileRegistry(async (path) => {
    const r = await fetch(`${REGISTRY_URL}${path}`);
    if (!r.ok) {
      throw new Error(`${path}: ${r.status}`);
    }
    return r.json();
  })),
  xrView: null,
  xrModes: [],
  sending: false,
  cfg: guiConfig(location.search),
  model: null,
  errors: [],
};

function linkView() {
  return app.link ? app.link.view() : { state: LinkState.IDLE, warning: null, statusAgeMs: null };
}

function currentModel() {
  return guiModel(app.status, linkView(), {
    localEstop: app.rig.estop,
    device: app.lastInput ? app.lastInput.device : null,
    mode: app.mode,
    cfg: app.cfg,
  });
}

// ---- the key and the session ----

function showKeyForm(message) {
  $('key-section').hidden = false;
  $('key-message').textContent = message ?? '';
}

async function useKey(k) {
  if (!globalThis.crypto?.subtle) {
    app.keyState = 'error';
    app.keyError = 'no WebCrypto here: open the page over https:// (or on localhost)';
    showKeyForm(app.keyError);
    return;
  }
  const auth = await HmacAuth.create(k.bytes);
  if (app.link) {
    app.link.close();
  }
  app.session = new OperatorSession(auth, randomSessionId());
  app.status = null;
  app.link = new Link(app.session, {
    url: linkUrl(location),
    onStatus: (status, verdict) => {
      app.status = status;
      app.statusVerdict = verdict;
    },
    onCamera: (frame) => showCamera(frame),
  });
  app.keyState = 'loaded';
  app.keyError = null;
  $('key-section').hidden = true;
  $('key-loaded').hidden = false;
  app.link.connect();
}

function setupKeyForm() {
  $('key-form').addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const r = parseKeyHex($('key-input').value);
    $('key-input').value = '';
    if (!r.ok) {
      app.keyState = 'error';
      app.keyError = keyErrorMessage(r.error);
      showKeyForm(app.keyError);
      return;
    }
    storeKey(localStorage, r.hex);
    await useKey(r);
  });
  $('forget-key').addEventListener('click', () => {
    forgetKey(localStorage);
    if (app.link) {
      app.link.close();
    }
    app.link = null;
    app.session = null;
    app.status = null;
    app.keyState = 'none';
    $('key-loaded').hidden = true;
    showKeyForm('key forgotten');
  });
}

// ---- camera frames ----

let cameraDecodes = 0;

async function showCamera(frame) {
  const mine = ++cameraDecodes;
  try {
    const bitmap = await createImageBitmap(new Blob([frame.image], { type: frame.mime }));
    if (mine !== cameraDecodes) {
      bitmap.close();  // a newer frame is being decoded
      return;
    }
    app.camera?.bitmap.close();
    app.camera = { bitmap, width: frame.width, height: frame.height,
                   counter: frame.counter.toString() };
  } catch {
    // an authentic frame whose picture does not decode: keep the previous picture
  }
}

// ---- sending ----

async function send(raw) {
  const input = sanitizeInput(raw, app.lastInput);
  app.lastInput = input;
  if (!app.link || app.sending) {
    return;
  }
  app.sending = true;
  try {
    await app.link.sendInput(input);
  } finally {
    app.sending = false;
  }
}

function desktopLoop() {
  const period = 1000 / SEND_HZ;
  let next = performance.now();
  let last = next;
  const tick = () => {
    const now = performance.now();
    if (app.mode === 'desktop') {
      const raw = app.rig.step((now - last) / 1000, firstStandardGamepad(navigator.getGamepads?.()));
      app.controllers = [];
      send(raw);
    }
    last = now;
    app.link?.check(now);
    // A fixed schedule: late ticks do not pile up, early ones wait.
    next = Math.max(next + period, now + 1);
    setTimeout(tick, next - performance.now());
  };
  setTimeout(tick, 0);
}

function setupKeyboard() {
  window.addEventListener('keydown', (ev) => {
    if (ev.target instanceof HTMLInputElement) {
      return;
    }
    if (app.rig.keyDown(ev.code)) {
      ev.preventDefault();
    }
  });
  window.addEventListener('keyup', (ev) => app.rig.keyUp(ev.code));
  window.addEventListener('blur', () => app.rig.releaseAll());
  $('estop').addEventListener('click', () => app.rig.setEstop(true));
  $('release').addEventListener('click', () => app.rig.setEstop(false));
  $('reconnect').addEventListener('click', () => app.link?.reconnect());
}

// ---- the headset ----

let lastXrPanelMs = 0;

function onXrFrame(frame, refSpace) {
  const r = app.xrInput.read(frame, refSpace, app.rig.estop);
  app.controllers = r.controllers;
  send(r.input);
  const now = performance.now();
  app.link?.check(now);
  if (now - lastXrPanelMs >= XR_PANEL_PERIOD_MS) {
    lastXrPanelMs = now;
    drawScreenPanel();
    app.xrView.panelChanged();
  }
}

// Loaded before any button is pressed: requestSession needs the click's user activation,
// which a first module load inside the click could outlast. One load, shared: a click on
// "Enter VR" while it is under way waits for it rather than making a second view (whose
// frames would then update the other view's panel texture, freezing the one shown).
let xrViewLoad = null;

function loadXrView() {
  xrViewLoad ??= import('./xr_view.js').then(({ XrView }) => {
    app.xrView = new XrView($('panel'), onXrFrame, () => {
      app.mode = 'desktop';
    });
  }).catch((e) => {
    xrViewLoad = null;  // a later click tries again
    throw e;
  });
  return xrViewLoad;
}

async function enterXr(mode) {
  try {
    if (!app.xrView) {
      await loadXrView();
    }
    const session = await app.xrView.start(mode);
    app.xrInput.attach(session);
    app.mode = mode;
  } catch (e) {
    app.errors.push(`${mode}: ${e.message}`);
    $('xr-message').textContent = `could not start ${mode}: ${e.message}`;
  }
}

async function setupXr() {
  app.xrModes = await offeredModes();
  $('enter-vr').hidden = !app.xrModes.includes('immersive-vr');
  $('enter-ar').hidden = !app.xrModes.includes('immersive-ar');
  $('enter-vr').addEventListener('click', () => enterXr('immersive-vr'));
  $('enter-ar').addEventListener('click', () => enterXr('immersive-ar'));
  if (app.xrModes.length === 0) {
    $('xr-message').textContent = 'no headset here: desktop mode (keys below)';
    return;
  }
  try {
    await loadXrView();
  } catch (e) {
    app.errors.push(`three.js: ${e.message}`);
    $('xr-message').textContent = `the headset view cannot load: ${e.message}`;
  }
}

// ---- the panel ----

function drawScreenPanel() {
  app.model = currentModel();
  const ctx = $('panel').getContext('2d');
  drawPanel(ctx, app.model, app.camera?.bitmap ?? null);
  const line = $('link-line');
  line.textContent = app.model.link.text;
  line.className = app.model.link.ok ? 'ok' : 'bad';
  $('reconnect').hidden = linkView().state !== LinkState.REFUSED;
}

function drawLoop() {
  if (app.mode === 'desktop') {
    drawScreenPanel();
  }
  requestAnimationFrame(drawLoop);
}

// ---- the debug hook (read-only: copies, hex strings for u64 and bytes) ----

function exposeDebugHook() {
  const hook = {
    state: () => ({
      mode: app.mode,
      xrModes: [...app.xrModes],
      key: app.keyState,
      keyError: app.keyError,
      link: linkView(),
      sessionId: app.session ? u64Hex(app.session.sessionId) : null,
      robotNonce: app.session ? u64Hex(app.session.robotNonce) : null,
      counter: app.session ? app.session.counter.toString() : null,
      status: app.status ? structuredClone(app.status) : null,
      statusVerdict: app.statusVerdict,
      input: app.lastInput ? structuredClone(app.lastInput) : null,
      controllers: structuredClone(app.controllers),
      estop: app.rig.estop,
      camera: app.camera ? { width: app.camera.width, height: app.camera.height,
                             counter: app.camera.counter } : null,
      errors: [...app.errors],
    }),
    lastPacket: () => {
      const p = app.link?.lastPacket();
      return p ? toHex(p) : null;
    },
    counters: () => (app.link ? app.link.counters() : null),
    gui: () => structuredClone(app.model ?? currentModel()),
  };
  Object.defineProperty(window, 'teleopPage', { value: Object.freeze(hook), writable: false });
}

async function main() {
  exposeDebugHook();
  setupKeyForm();
  setupKeyboard();
  const fromFragment = takeKeyFromLocation(location, history, localStorage);
  // A key in the fragment that does not parse is reported, not replaced by a stored one.
  const key = fromFragment ?? loadStoredKey(localStorage);
  if (fromFragment && !fromFragment.ok) {
    app.keyState = 'error';
    app.keyError = keyErrorMessage(fromFragment.error);
  }
  if (key?.ok) {
    await useKey(key);
  } else {
    showKeyForm(app.keyError ?? 'enter the link key (64 hex digits) or open the QR code\'s URL');
  }
  await setupXr();
  desktopLoop();
  requestAnimationFrame(drawLoop);
}

main().catch((e) => {
  app.errors.push(e.message);
  $('xr-message').textContent = `page error: ${e.message}`;
});
