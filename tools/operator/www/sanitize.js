// Makes any raw input one the operator-input encoder (packet.js) and the robot's decoder
// accept, whatever the runtime, the keyboard or a bug produced: NaN, +-Inf, huge values,
// missing fields. The replacements are the safe reading of each field:
// - a pose with a non-finite or out-of-range component (|p| > 100 m, |q_i| > 1.01, as
//   binary32) becomes untracked at the origin with the identity: the core holds that arm
//   or the head and asks for re-engagement, as for any tracking loss. A non-unit
//   quaternion inside the bound passes unchanged: the core's own check flags it.
// - grip and trigger are clamped to [0, 1]; a non-finite one keeps the previous sample's
//   value (0 without one), as the core keeps a button's state on an invalid value.
// - pad components are clamped to [-1, 1]; a non-finite one is 0 (the pad at rest).
// - the device is 0 (Vive wand) only when it is exactly 0, else 1 (Quest 3).
// - e-stop: anything truthy is a stop; menu, pad pressed and tracked must be exactly true
//   (or 1).

import { MAX_POSITION_M, MAX_QUAT_COMPONENT, inRangeF32 } from './packet.js';

const isTrue = (v) => v === true || v === 1;

function clamp(v, lo, hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

function pose(p) {
  const position = p && Array.isArray(p.position) ? p.position : null;
  const orientation = p && Array.isArray(p.orientation) ? p.orientation : null;
  const ok = position !== null && position.length === 3 && orientation !== null &&
             orientation.length === 4 &&
             position.every((v) => inRangeF32(v, -MAX_POSITION_M, MAX_POSITION_M)) &&
             orientation.every((v) => inRangeF32(v, -MAX_QUAT_COMPONENT, MAX_QUAT_COMPONENT));
  if (!ok) {
    return { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0] };
  }
  return { tracked: isTrue(p.tracked), position: [...position], orientation: [...orientation] };
}

function analog(v, previous) {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    return previous;
  }
  return clamp(v, 0, 1);
}

function padComponent(v) {
  return typeof v === 'number' && Number.isFinite(v) ? clamp(v, -1, 1) : 0;
}

function hand(h, previous) {
  const src = h ?? {};
  const pad = Array.isArray(src.pad) ? src.pad : [];
  return {
    ...pose(src),
    grip: analog(src.grip, previous?.grip ?? 0),
    trigger: analog(src.trigger, previous?.trigger ?? 0),
    pad: [padComponent(pad[0]), padComponent(pad[1])],
    menu: isTrue(src.menu),
    padPressed: isTrue(src.padPressed),
  };
}

/**
 * A copy of `raw` that encodes (packet.js operatorInputInRange holds for it). `previous`:
 * the last sanitized input, whose grip and trigger stand in for non-finite ones.
 */
export function sanitizeInput(raw, previous = null) {
  const r = raw ?? {};
  const hands = Array.isArray(r.hands) ? r.hands : [];
  return {
    device: r.device === 0 ? 0 : 1,
    estop: Boolean(r.estop),
    head: pose(r.head),
    hands: [hand(hands[0], previous?.hands?.[0]), hand(hands[1], previous?.hands?.[1])],
  };
}
