// What the operator's panel shows, from the last accepted status packet and the link: the
// elements of the simulator's GUI frame (host_sim/render_gui.cpp, gui.png) and the link's
// own state. A pure function of its arguments (no drawing), so tests check every element;
// gui.js draws the model on the screen and in the headset alike.

import { Estop, Proximity } from './packet.js';

/** Limit flags (io::LimitFlag) and input flags (io::InputFlag) the panel reads. */
export const LimitFlag = Object.freeze({
  HEAD_PAN: 1 << 0,
  HEAD_TILT: 1 << 1,
  LEFT_ARM_JOINT: 1 << 2,
  RIGHT_ARM_JOINT: 1 << 3,
  LEFT_ARM_REACH: 1 << 4,
  RIGHT_ARM_REACH: 1 << 5,
  LEFT_ARM_EXTENSION: 1 << 6,
  RIGHT_ARM_EXTENSION: 1 << 7,
  TORSO: 1 << 8,
  BASE_SPEED: 1 << 9,
  JOINT_VELOCITY: 1 << 10,
  BASE_GUARD: 1 << 11,
});
export const InputFlag = Object.freeze({
  LOST: 1 << 0,
  INVALID_HEAD: 1 << 1,
  INVALID_LEFT: 1 << 2,
  INVALID_RIGHT: 1 << 3,
  INVALID_PADS: 1 << 4,
  TRACKING_LOST_LEFT: 1 << 5,
  TRACKING_LOST_RIGHT: 1 << 6,
  TRACKING_LOST_HEAD: 1 << 7,
  ESTOP: 1 << 8,
  ROBOT_LOST: 1 << 9,
});

/**
 * The robot's parameters the panel prints (the core's defaults, docs/control-loop.md); a
 * robot run with others can be matched with the page's query parameters (main.js).
 * footprintM: the base's radius when the status does not reveal it (gui_model derives it
 * from the mini-map: the nearest return's range minus the reported distance).
 */
export const DEFAULT_GUI_CONFIG = Object.freeze({
  deltaArmM: 0.7,
  dampingAlpha: 0.5,
  proximityRedM: 0.1,
  footprintM: 0.3,
  minimapRangeM: 1.5,
  statusOldMs: 500,
});

export const Colors = Object.freeze({
  active: '#26b34d',
  paused: '#737373',
  homing: '#3380f2',
  warning: '#ff9919',
  red: '#ff3333',
  caution: '#ffbf33',
  clear: '#4de666',
  noScan: '#999999',
  ok: '#4de666',
});

/** A threshold as the simulator's GUI prints it ("0.7", "0.55"). */
export function shortNum(v) {
  return String(Number(v.toPrecision(6)));
}

/** "MM:SS" of a countdown [s], rounded up as the simulator does. */
export function countdownText(remainingS) {
  const left = Math.max(0, Math.ceil(remainingS));
  const mm = Math.floor(left / 60);
  const ss = left % 60;
  return `${String(mm).padStart(2, '0')}:${String(ss).padStart(2, '0')}`;
}

function armModel(name, a, cfg) {
  if (!a) {
    return { name, state: 'NO STATUS', color: Colors.paused, line: '', warning: null };
  }
  const state = a.homing ? 'HOMING' : a.engaged ? 'ACTIVE' : 'PAUSED';
  return {
    name,
    state,
    color: a.homing ? Colors.homing : a.engaged ? Colors.active : Colors.paused,
    line: `gripper ${a.gripperClosed ? 'closed' : 'open'}   reach ${a.extensionM.toFixed(2)} m`,
    warning: a.extensionWarning ? `ARM EXTENDED > ${shortNum(cfg.deltaArmM)} m` : null,
  };
}

/** The base's footprint radius as the mini-map reveals it, or the configured one. */
export function footprintFromMinimap(m, fallbackM) {
  if (!m || m.count === 0 || !(m.minDistanceM > 0)) {
    return fallbackM;
  }
  let nearest = Infinity;
  for (const [x, y] of m.points) {
    nearest = Math.min(nearest, Math.hypot(x, y));
  }
  const f = nearest - m.minDistanceM;
  return f > 0 && f < 2 ? f : fallbackM;
}

const PROXIMITY_COLOR = {
  [Proximity.CLEAR]: Colors.clear,
  [Proximity.CAUTION]: Colors.caution,
  [Proximity.RED]: Colors.red,
  [Proximity.NO_SCAN]: Colors.noScan,
};

function minimapModel(m, cfg) {
  if (!m) {
    return null;
  }
  const footprintM = footprintFromMinimap(m, cfg.footprintM);
  return {
    proximity: m.proximity,
    red: m.proximity === Proximity.RED,
    color: PROXIMITY_COLOR[m.proximity],
    footprintM,
    redRadiusM: footprintM + cfg.proximityRedM,
    rangeM: cfg.minimapRangeM,
    points: m.points.filter(([x, y]) => Math.hypot(x, y) <= cfg.minimapRangeM),
    text: m.proximity === Proximity.NO_SCAN ? 'no scan' : `nearest ${m.minDistanceM.toFixed(2)} m`,
  };
}

/** The warning lines of a status, in the simulator's order, then the page's own. */
export function statusWarnings(s, cfg = DEFAULT_GUI_CONFIG) {
  const w = [];
  const l = s.limitsHit;
  const f = s.inputFlags;
  if (f & InputFlag.LOST) w.push('INPUT LOST - base stopped');
  if (f & (InputFlag.TRACKING_LOST_LEFT | InputFlag.TRACKING_LOST_RIGHT)) {
    w.push('CONTROLLER TRACKING LOST');
  }
  if (s.dampingActive) w.push(`BASE SLOWED (x${shortNum(cfg.dampingAlpha)})`);
  if (l & LimitFlag.HEAD_PAN) w.push('HEAD PAN LIMIT');
  if (l & LimitFlag.HEAD_TILT) w.push('HEAD TILT LIMIT');
  if (l & (LimitFlag.LEFT_ARM_REACH | LimitFlag.RIGHT_ARM_REACH)) w.push('ARM CANNOT REACH');
  if (l & (LimitFlag.LEFT_ARM_JOINT | LimitFlag.RIGHT_ARM_JOINT)) w.push('ARM JOINT LIMIT');
  if (l & LimitFlag.TORSO) w.push('TORSO AT LIMIT');
  if (s.minimap.proximity === Proximity.RED) w.push(`OBSTACLE < ${shortNum(cfg.proximityRedM)} m`);
  if (s.minimap.proximity === Proximity.NO_SCAN) w.push('NO LIDAR SCAN');
  // Beyond the simulator's picture: what a real link and robot add.
  if (s.guardActive) w.push('OBSTACLE GUARD - base held back');
  if (f & InputFlag.TRACKING_LOST_HEAD) w.push('HEADSET TRACKING LOST');
  if (f & (InputFlag.INVALID_HEAD | InputFlag.INVALID_LEFT | InputFlag.INVALID_RIGHT |
           InputFlag.INVALID_PADS)) {
    w.push('INVALID INPUT - held');
  }
  if (f & InputFlag.ROBOT_LOST) w.push('ROBOT STATE LOST - all held');
  return w;
}

function estopModel(s, localEstop) {
  const state = s ? s.estop : Estop.CLEAR;
  if (state === Estop.LATCHED) {
    return { state: 'LATCHED', text: 'E-STOP', color: Colors.red };
  }
  if (state === Estop.RELEASED) {
    return { state: 'RELEASED', text: 'E-STOP released: hold both triggers 1 s to resume',
             color: Colors.warning };
  }
  if (localEstop) {
    return { state: 'SENT', text: 'E-STOP sent', color: Colors.red };
  }
  return { state: 'CLEAR', text: null, color: null };
}

function linkModel(link, statusAgeMs, cfg) {
  if (link.warning) {
    return { ok: false, text: link.warning };
  }
  switch (link.state) {
    case 'open':
      if (statusAgeMs === null) {
        return { ok: false, text: 'link open: waiting for the robot' };
      }
      if (statusAgeMs > cfg.statusOldMs) {
        return { ok: false, text: `status ${(statusAgeMs / 1000).toFixed(1)} s old` };
      }
      return { ok: true, text: 'LINK OK' };
    case 'connecting':
      return { ok: false, text: 'connecting to the robot' };
    default:
      return { ok: false, text: 'not connected' };
  }
}

/**
 * The panel's model. status: the last accepted status (packet.js decodeStatusPayload) or
 * null; link: Link.view(); extras: {localEstop (the page's e-stop is being sent), device
 * (0|1|null), mode ('desktop' | 'immersive-vr' | 'immersive-ar'), cfg}.
 */
export function guiModel(status, link, extras = {}) {
  const cfg = { ...DEFAULT_GUI_CONFIG, ...(extras.cfg ?? {}) };
  const s = status;
  return {
    arms: [armModel('LEFT ARM', s?.arms[0], cfg), armModel('RIGHT ARM', s?.arms[1], cfg)],
    torso: s ? { fraction: Math.min(1, Math.max(0, s.torsoFraction)),
                 text: `${s.torsoLiftM.toFixed(2)} m` } : null,
    minimap: s ? minimapModel(s.minimap, cfg) : null,
    countdown: s && s.hasTimeLimit
      ? { text: countdownText(s.remainingS), red: s.remainingS < 60 } : null,
    warnings: s ? statusWarnings(s, cfg) : [],
    estop: estopModel(s, extras.localEstop === true),
    link: linkModel(link, link.statusAgeMs ?? null, cfg),
    footer: s ? `tick ${s.tick}` : 'no status yet',
    device: extras.device ?? null,
    mode: extras.mode ?? 'desktop',
  };
}
