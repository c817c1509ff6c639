// The headset's input, once per XR frame: the WebXR session (immersive-vr, and immersive-ar
// where the browser offers it, the Quest 3's passthrough), the local-floor reference space
// (OpenXR's stage axes: frames.js), the viewer pose as the head, and both controllers' grip
// poses, buttons and axes through their xr-standard gamepads and the device mapping
// (devices.js).

import { trackedPoseFromXRPose } from './frames.js';
import { detectDevice, mappingFromLayout, readHand } from './devices.js';

export const XR_MODES = Object.freeze(['immersive-vr', 'immersive-ar']);
export const REFERENCE_SPACE = 'local-floor';

/** The immersive modes this browser offers, in XR_MODES order (none without WebXR). */
export async function offeredModes(xr = globalThis.navigator?.xr) {
  const out = [];
  if (!xr) {
    return out;
  }
  for (const mode of XR_MODES) {
    try {
      if (await xr.isSessionSupported(mode)) {
        out.push(mode);
      }
    } catch {
      // a mode the browser cannot even ask about is not offered
    }
  }
  return out;
}

/** Requests an immersive session of `mode` with the local-floor space it needs. */
export function requestXrSession(mode, xr = globalThis.navigator.xr) {
  return xr.requestSession(mode, { requiredFeatures: [REFERENCE_SPACE] });
}

function untrackedHand() {
  return { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0], grip: 0, trigger: 0,
           pad: [0, 0], menu: false, padPressed: false };
}

/** One session's controllers and their mappings. */
export class XrInput {
  /** registry: a devices.js ProfileRegistry (or null: the fixed xr-standard indices). */
  constructor(registry = null) {
    this.registry_ = registry;
    this.mappings_ = new Map();
    this.pending_ = new Set();
  }

  /** Resolves when every registry layout asked for so far has been read (or given up). */
  whenMapped() {
    return Promise.all([...this.pending_]).then(() => undefined);
  }

  /** Follows the session's input sources (controllers connected, swapped, put down). */
  attach(session) {
    this.mappings_.clear();
    session.addEventListener('inputsourceschange', (ev) => {
      for (const src of ev.removed ?? []) {
        this.mappings_.delete(src);
      }
      for (const src of ev.added ?? []) {
        this.add_(src);
      }
    });
    for (const src of session.inputSources ?? []) {
      this.add_(src);
    }
  }

  // The device is known from the profile ids at once; the registry's layout follows.
  add_(src) {
    this.mappings_.set(src, mappingFromLayout(detectDevice(src.profiles).kind, null));
    if (this.registry_) {
      const p = this.registry_.mappingFor(src.profiles, src.handedness).then((m) => {
        if (this.mappings_.has(src)) {
          this.mappings_.set(src, m);
        }
      });
      this.pending_.add(p);
      p.finally(() => this.pending_.delete(p));
    }
  }

  /**
   * This frame's raw input (sanitize.js takes it from there) and what the panel shows
   * about the controllers: {input, controllers: [{handedness, profiles, kind, device}]}.
   * A hand without a controller, or whose pose the runtime does not give, is untracked.
   */
  read(frame, refSpace, estop = false) {
    const viewer = frame.getViewerPose(refSpace);
    const head = trackedPoseFromXRPose(viewer ?? null);
    const hands = [untrackedHand(), untrackedHand()];
    const devices = [null, null];
    const controllers = [];
    for (const src of frame.session.inputSources ?? []) {
      const side = src.handedness === 'left' ? 0 : src.handedness === 'right' ? 1 : -1;
      if (side < 0 || !src.gripSpace) {
        continue;
      }
      const m = this.mappings_.get(src) ?? mappingFromLayout(detectDevice(src.profiles).kind, null);
      const pose = frame.getPose(src.gripSpace, refSpace);
      hands[side] = { ...trackedPoseFromXRPose(pose ?? null), ...readHand(src.gamepad, m) };
      devices[side] = m.device;
      controllers.push({ handedness: src.handedness, profiles: [...(src.profiles ?? [])],
                         kind: m.kind, device: m.device });
    }
    // One device a packet: the right controller's decides (it drives torso and yaw).
    const device = devices[1] ?? devices[0] ?? 1;
    return { input: { device, estop, head, hands }, controllers };
  }
}
