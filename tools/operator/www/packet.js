// The link's packets, protocol version 2, byte for byte as firmware/protocol/*.hpp write and
// read them (layouts: docs/protocol.md): the operator-input packet (184 bytes, "TOPI") this
// page sends and the status packet (684 bytes, "TOPS") it receives, each ended by a 16-byte
// tag, HMAC-SHA-256 under the pre-shared key truncated to 128 bits (WebCrypto). u64 header
// fields are BigInt; every real travels as a little-endian binary32.
//
// The encoders check every range the C++ decoders check, on the binary32 value, and refuse
// (status 'bad_value') rather than emit a packet the other side would reject; sanitize.js
// makes any raw input pass them.

export const PROTOCOL_VERSION = 2;
export const HEADER_BYTES = 40;
export const TAG_BYTES = 16;
export const OPERATOR_INPUT_BYTES = 184;
export const STATUS_BYTES = 684;
export const MINIMAP_POINTS = 72;

/** Four ASCII bytes as the little-endian u32 they are on the wire. */
export function magic(s) {
  return (s.charCodeAt(0) | (s.charCodeAt(1) << 8) | (s.charCodeAt(2) << 16) |
          (s.charCodeAt(3) << 24)) >>> 0;
}
export const OPERATOR_INPUT_MAGIC = magic('TOPI');
export const STATUS_MAGIC = magic('TOPS');

/** Ranges (firmware/protocol/ranges.hpp), compared with binary32 values as the C++ does. */
export const MAX_POSITION_M = Math.fround(100);
export const MAX_QUAT_COMPONENT = Math.fround(1.01);
export const MAX_PAD_COMPONENT = 1;
export const MAX_STATUS_MAGNITUDE = Math.fround(10000);

/** Device ids (io::InputDevice). */
export const Device = Object.freeze({ VIVE_WAND: 0, QUEST3: 1 });
/** Status e-stop states (io::EstopState) and mini-map proximity (io::Proximity). */
export const Estop = Object.freeze({ CLEAR: 0, LATCHED: 1, RELEASED: 2 });
export const Proximity = Object.freeze({ CLEAR: 0, CAUTION: 1, RED: 2, NO_SCAN: 3 });

/** Outcomes of an encode or of the frame check (protocol::ProtocolStatus's names). */
export const ProtocolStatus = Object.freeze({
  OK: 'ok',
  TOO_SHORT: 'too_short',
  BAD_MAGIC: 'bad_magic',
  BAD_LENGTH: 'bad_length',
  BAD_VERSION: 'bad_version',
  BAD_VALUE: 'bad_value',
});

// Header offsets.
const OFF_FLAGS = 5;
const OFF_LENGTH = 6;
const OFF_SESSION = 8;
const OFF_COUNTER = 16;
const OFF_TIMESTAMP = 24;
const OFF_PEER = 32;

// Operator input: payload offsets and bits (operator_input_packet.hpp).
const FLAG_ESTOP = 1;
const OFF_DEVICE = 40;
const OFF_HEAD_FLAGS = 41;
const OFF_HEAD_POSE = 44;
const OFF_HANDS = 72;
const HAND_BYTES = 48;
const BIT_TRACKED = 1;
const BIT_MENU = 2;
const BIT_PAD_PRESSED = 4;

// Status: payload offsets and bits (status_packet.hpp).
const OFF_TICK = 40;
const OFF_ARMS = 44;
const OFF_TORSO_LIFT = 60;
const OFF_TORSO_FRACTION = 64;
const OFF_REMAINING = 68;
const OFF_LIMITS = 72;
const OFF_INPUT_FLAGS = 76;
const OFF_STATUS_FLAGS = 80;
const OFF_PROXIMITY = 81;
const OFF_COUNT = 82;
const OFF_ESTOP = 84;
const OFF_RESERVED = 85;
const OFF_MIN_DISTANCE = 88;
const OFF_POINTS = 92;
const ARM_ENGAGED = 1;
const ARM_HOMING = 2;
const ARM_GRIPPER_CLOSED = 4;
const ARM_EXTENSION_WARNING = 8;
const ARM_MASK = 0x0f;
const ST_DAMPING = 1;
const ST_HAS_TIME_LIMIT = 2;
const ST_GUARD_ACTIVE = 4;
const ST_MASK = 0x07;

const U64_MASK = (1n << 64n) - 1n;

/** The WebCrypto of this realm (browsers, Node >= 19); Node 18 passes node:crypto's. */
export function defaultCrypto() {
  return globalThis.crypto;
}

/**
 * HMAC-SHA-256/128 under one pre-shared 256-bit key: the link's MessageAuthenticator.
 * create() imports the key as a non-extractable CryptoKey.
 */
export class HmacAuth {
  constructor(cryptoKey, subtle) {
    this.key_ = cryptoKey;
    this.subtle_ = subtle;
  }

  /** keyBytes: 32 bytes. cryptoImpl: a WebCrypto (default: globalThis.crypto). */
  static async create(keyBytes, cryptoImpl = defaultCrypto()) {
    if (!(keyBytes instanceof Uint8Array) || keyBytes.length !== 32) {
      throw new TypeError('the link key is 32 bytes');
    }
    const subtle = cryptoImpl.subtle;
    const key = await subtle.importKey('raw', keyBytes, { name: 'HMAC', hash: 'SHA-256' }, false,
                                       ['sign']);
    return new HmacAuth(key, subtle);
  }

  /** The first 16 bytes of HMAC-SHA-256(key, msg). */
  async tag(msg) {
    const full = new Uint8Array(await this.subtle_.sign('HMAC', this.key_, msg));
    return full.slice(0, TAG_BYTES);
  }

  /** True when `tag` (16 bytes) is msg's tag; compares every byte whatever differs. */
  async verify(msg, tag) {
    const want = await this.tag(msg);
    let diff = tag.length ^ TAG_BYTES;
    for (let i = 0; i < TAG_BYTES; ++i) {
      diff |= want[i] ^ (tag[i] ?? 0);
    }
    return diff === 0;
  }
}

function view(bytes) {
  return new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}

function u64(v) {
  return BigInt.asUintN(64, BigInt(v));
}

/** True when v is finite and lo <= v <= hi, v taken as the binary32 the wire carries. */
export function inRangeF32(v, lo, hi) {
  if (typeof v !== 'number') {
    return false;
  }
  const f = Math.fround(v);
  return Number.isFinite(f) && f >= lo && f <= hi;
}

/** Writes the 40-byte header of a `size`-byte packet. */
function putHeader(dv, packetMagic, size, flags, h) {
  dv.setUint32(0, packetMagic, true);
  dv.setUint8(4, PROTOCOL_VERSION);
  dv.setUint8(OFF_FLAGS, flags);
  dv.setUint16(OFF_LENGTH, size, true);
  dv.setBigUint64(OFF_SESSION, u64(h.sessionId), true);
  dv.setBigUint64(OFF_COUNTER, u64(h.counter), true);
  dv.setBigUint64(OFF_TIMESTAMP, u64(h.timestampNs), true);
  dv.setBigUint64(OFF_PEER, u64(h.peer), true);
}

/** The header's variable fields: {flags, sessionId, counter, timestampNs, peer} (BigInt). */
export function readHeader(bytes) {
  const dv = view(bytes);
  return {
    flags: dv.getUint8(OFF_FLAGS),
    sessionId: dv.getBigUint64(OFF_SESSION, true),
    counter: dv.getBigUint64(OFF_COUNTER, true),
    timestampNs: dv.getBigUint64(OFF_TIMESTAMP, true),
    peer: dv.getBigUint64(OFF_PEER, true),
  };
}

/**
 * The checks before any tag (protocol::check_frame), in order: a header and a tag
 * ('too_short'), the magic, the length field equal to the datagram's and the layout's size,
 * the version.
 */
export function checkFrame(bytes, packetMagic, size) {
  if (bytes.length < HEADER_BYTES + TAG_BYTES) {
    return ProtocolStatus.TOO_SHORT;
  }
  const dv = view(bytes);
  if (dv.getUint32(0, true) !== packetMagic) {
    return ProtocolStatus.BAD_MAGIC;
  }
  const length = dv.getUint16(OFF_LENGTH, true);
  if (length !== bytes.length || length !== size) {
    return ProtocolStatus.BAD_LENGTH;
  }
  if (dv.getUint8(4) !== PROTOCOL_VERSION) {
    return ProtocolStatus.BAD_VERSION;
  }
  return ProtocolStatus.OK;
}

function poseInRange(p) {
  return p !== null && typeof p === 'object' && Array.isArray(p.position) && p.position.length === 3 &&
         Array.isArray(p.orientation) && p.orientation.length === 4 &&
         p.position.every((v) => inRangeF32(v, -MAX_POSITION_M, MAX_POSITION_M)) &&
         p.orientation.every((v) => inRangeF32(v, -MAX_QUAT_COMPONENT, MAX_QUAT_COMPONENT));
}

function handInRange(h) {
  return poseInRange(h) && inRangeF32(h.grip, 0, 1) && inRangeF32(h.trigger, 0, 1) &&
         Array.isArray(h.pad) && h.pad.length === 2 &&
         h.pad.every((v) => inRangeF32(v, -MAX_PAD_COMPONENT, MAX_PAD_COMPONENT));
}

/**
 * True when `input` encodes: a known device and every value in range. The input:
 *   { device: 0|1, estop: bool,
 *     head: { tracked, position: [x, y, z] (m), orientation: [w, x, y, z] },
 *     hands: [left, right], each { tracked, position, orientation, grip, trigger,
 *                                  pad: [x, y], menu, padPressed } }
 * in the OpenXR stage frame (x right, y up, -z forward).
 */
export function operatorInputInRange(input) {
  return input !== null && typeof input === 'object' &&
         (input.device === Device.VIVE_WAND || input.device === Device.QUEST3) &&
         poseInRange(input.head) && Array.isArray(input.hands) && input.hands.length === 2 &&
         handInRange(input.hands[0]) && handInRange(input.hands[1]);
}

function putPose(dv, at, p) {
  for (let i = 0; i < 3; ++i) {
    dv.setFloat32(at + 4 * i, p.position[i], true);
  }
  for (let i = 0; i < 4; ++i) {
    dv.setFloat32(at + 12 + 4 * i, p.orientation[i], true);
  }
}

/**
 * Encodes `input` (see operatorInputInRange) under header
 * h = {sessionId, counter, timestampNs, peer} and tags it with `auth` (an HmacAuth).
 * Resolves to {status, bytes}: bytes (a 184-byte Uint8Array) only when status is 'ok';
 * 'bad_value' when a value is out of range or the device unknown.
 */
export async function encodeOperatorInput(input, h, auth) {
  const r = writeOperatorInput(input, h);
  if (r.status !== ProtocolStatus.OK) {
    return r;
  }
  r.bytes.set(await auth.tag(r.bytes.subarray(0, OPERATOR_INPUT_BYTES - TAG_BYTES)),
              OPERATOR_INPUT_BYTES - TAG_BYTES);
  return r;
}

/** encodeOperatorInput's synchronous part: the bytes with the tag still zero. */
export function writeOperatorInput(input, h) {
  if (!operatorInputInRange(input)) {
    return { status: ProtocolStatus.BAD_VALUE, bytes: null };
  }
  const bytes = new Uint8Array(OPERATOR_INPUT_BYTES);
  const dv = view(bytes);
  putHeader(dv, OPERATOR_INPUT_MAGIC, OPERATOR_INPUT_BYTES, input.estop ? FLAG_ESTOP : 0, h);
  dv.setUint8(OFF_DEVICE, input.device);
  dv.setUint8(OFF_HEAD_FLAGS, input.head.tracked ? BIT_TRACKED : 0);
  putPose(dv, OFF_HEAD_POSE, input.head);
  for (let side = 0; side < 2; ++side) {
    const c = input.hands[side];
    const at = OFF_HANDS + side * HAND_BYTES;
    putPose(dv, at, c);
    dv.setFloat32(at + 28, c.grip, true);
    dv.setFloat32(at + 32, c.trigger, true);
    dv.setFloat32(at + 36, c.pad[0], true);
    dv.setFloat32(at + 40, c.pad[1], true);
    dv.setUint8(at + 44, (c.tracked ? BIT_TRACKED : 0) | (c.menu ? BIT_MENU : 0) |
                             (c.padPressed ? BIT_PAD_PRESSED : 0));
  }
  return { status: ProtocolStatus.OK, bytes };
}

function magnitudeOk(v) {
  return inRangeF32(v, -MAX_STATUS_MAGNITUDE, MAX_STATUS_MAGNITUDE);
}

/**
 * Checks and converts the payload of one whole status packet whose frame already passed
 * (protocol::decode_status_payload): null for a header flag, a reserved bit or byte, or a
 * value out of range. Does not look at the tag. The status:
 *   { tick, arms: [{engaged, homing, gripperClosed, extensionWarning, ikStatus, extensionM}
 *                  x 2 (left, right)],
 *     torsoLiftM, torsoFraction, remainingS, limitsHit, inputFlags,
 *     dampingActive, hasTimeLimit, guardActive, estop (0..2),
 *     minimap: { proximity (0..3), count, minDistanceM, points: [[x, y] (m, base frame)] } }
 */
export function decodeStatusPayload(bytes) {
  const dv = view(bytes);
  const flags = dv.getUint8(OFF_STATUS_FLAGS);
  const proximity = dv.getUint8(OFF_PROXIMITY);
  const count = dv.getUint16(OFF_COUNT, true);
  const estop = dv.getUint8(OFF_ESTOP);
  const lift = dv.getFloat32(OFF_TORSO_LIFT, true);
  const fraction = dv.getFloat32(OFF_TORSO_FRACTION, true);
  const remaining = dv.getFloat32(OFF_REMAINING, true);
  const minDistance = dv.getFloat32(OFF_MIN_DISTANCE, true);
  let ok = dv.getUint8(OFF_FLAGS) === 0 && (flags & ~ST_MASK) === 0 &&
           proximity <= Proximity.NO_SCAN && count <= MINIMAP_POINTS &&
           estop <= Estop.RELEASED && magnitudeOk(lift) && inRangeF32(fraction, 0, 1) &&
           inRangeF32(remaining, 0, MAX_STATUS_MAGNITUDE) && magnitudeOk(minDistance);
  for (let i = 0; ok && i < 3; ++i) {
    ok = dv.getUint8(OFF_RESERVED + i) === 0;
  }
  for (let side = 0; ok && side < 2; ++side) {
    const at = OFF_ARMS + 8 * side;
    ok = (dv.getUint8(at) & ~ARM_MASK) === 0 && dv.getUint16(at + 2, true) === 0 &&
         magnitudeOk(dv.getFloat32(at + 4, true));
  }
  for (let i = 0; ok && i < MINIMAP_POINTS; ++i) {
    const at = OFF_POINTS + 8 * i;
    // Unused points are all zero bits, as the encoder writes them (-0.0 would not do).
    ok = i < count
      ? magnitudeOk(dv.getFloat32(at, true)) && magnitudeOk(dv.getFloat32(at + 4, true))
      : dv.getUint32(at, true) === 0 && dv.getUint32(at + 4, true) === 0;
  }
  if (!ok) {
    return null;
  }
  const arms = [0, 1].map((side) => {
    const at = OFF_ARMS + 8 * side;
    const a = dv.getUint8(at);
    return {
      engaged: (a & ARM_ENGAGED) !== 0,
      homing: (a & ARM_HOMING) !== 0,
      gripperClosed: (a & ARM_GRIPPER_CLOSED) !== 0,
      extensionWarning: (a & ARM_EXTENSION_WARNING) !== 0,
      ikStatus: dv.getUint8(at + 1),
      extensionM: dv.getFloat32(at + 4, true),
    };
  });
  const points = [];
  for (let i = 0; i < count; ++i) {
    points.push([dv.getFloat32(OFF_POINTS + 8 * i, true),
                 dv.getFloat32(OFF_POINTS + 8 * i + 4, true)]);
  }
  return {
    tick: dv.getUint32(OFF_TICK, true),
    arms,
    torsoLiftM: lift,
    torsoFraction: fraction,
    remainingS: remaining,
    limitsHit: dv.getUint32(OFF_LIMITS, true),
    inputFlags: dv.getUint32(OFF_INPUT_FLAGS, true),
    dampingActive: (flags & ST_DAMPING) !== 0,
    hasTimeLimit: (flags & ST_HAS_TIME_LIMIT) !== 0,
    guardActive: (flags & ST_GUARD_ACTIVE) !== 0,
    estop,
    minimap: { proximity, count, minDistanceM: minDistance, points },
  };
}

function statusInRange(s) {
  const m = s.minimap;
  let ok = Number.isInteger(m.count) && m.count >= 0 && m.count <= MINIMAP_POINTS &&
           Array.isArray(m.points) && m.points.length >= m.count &&
           Number.isInteger(m.proximity) && m.proximity >= 0 &&
           m.proximity <= Proximity.NO_SCAN && Number.isInteger(s.estop) && s.estop >= 0 &&
           s.estop <= Estop.RELEASED && magnitudeOk(s.torsoLiftM) &&
           inRangeF32(s.torsoFraction, 0, 1) &&
           inRangeF32(s.remainingS, 0, MAX_STATUS_MAGNITUDE) && magnitudeOk(m.minDistanceM);
  for (const a of s.arms) {
    ok = ok && magnitudeOk(a.extensionM);
  }
  for (let i = 0; ok && i < m.count; ++i) {
    ok = magnitudeOk(m.points[i][0]) && magnitudeOk(m.points[i][1]);
  }
  return ok;
}

/**
 * Encodes a status (decodeStatusPayload's shape; minimap.points may hold more than count)
 * under header h and tags it: what the robot sends. The page only receives statuses; this
 * is for the tests and a stand-in robot. Resolves to {status, bytes} like
 * encodeOperatorInput.
 */
export async function encodeStatus(s, h, auth) {
  if (!statusInRange(s)) {
    return { status: ProtocolStatus.BAD_VALUE, bytes: null };
  }
  const bytes = new Uint8Array(STATUS_BYTES);
  const dv = view(bytes);
  putHeader(dv, STATUS_MAGIC, STATUS_BYTES, 0, h);
  dv.setUint32(OFF_TICK, s.tick >>> 0, true);
  for (let side = 0; side < 2; ++side) {
    const a = s.arms[side];
    const at = OFF_ARMS + 8 * side;
    dv.setUint8(at, (a.engaged ? ARM_ENGAGED : 0) | (a.homing ? ARM_HOMING : 0) |
                        (a.gripperClosed ? ARM_GRIPPER_CLOSED : 0) |
                        (a.extensionWarning ? ARM_EXTENSION_WARNING : 0));
    dv.setUint8(at + 1, a.ikStatus & 0xff);
    dv.setFloat32(at + 4, a.extensionM, true);
  }
  dv.setFloat32(OFF_TORSO_LIFT, s.torsoLiftM, true);
  dv.setFloat32(OFF_TORSO_FRACTION, s.torsoFraction, true);
  dv.setFloat32(OFF_REMAINING, s.remainingS, true);
  dv.setUint32(OFF_LIMITS, s.limitsHit >>> 0, true);
  dv.setUint32(OFF_INPUT_FLAGS, s.inputFlags >>> 0, true);
  dv.setUint8(OFF_STATUS_FLAGS, (s.dampingActive ? ST_DAMPING : 0) |
                                    (s.hasTimeLimit ? ST_HAS_TIME_LIMIT : 0) |
                                    (s.guardActive ? ST_GUARD_ACTIVE : 0));
  dv.setUint8(OFF_PROXIMITY, s.minimap.proximity);
  dv.setUint16(OFF_COUNT, s.minimap.count, true);
  dv.setUint8(OFF_ESTOP, s.estop);
  dv.setFloat32(OFF_MIN_DISTANCE, s.minimap.minDistanceM, true);
  for (let i = 0; i < s.minimap.count; ++i) {
    dv.setFloat32(OFF_POINTS + 8 * i, s.minimap.points[i][0], true);
    dv.setFloat32(OFF_POINTS + 8 * i + 4, s.minimap.points[i][1], true);
  }
  bytes.set(await auth.tag(bytes.subarray(0, STATUS_BYTES - TAG_BYTES)), STATUS_BYTES - TAG_BYTES);
  return { status: ProtocolStatus.OK, bytes };
}

/** Lowercase hex of a byte array. */
export function toHex(bytes) {
  let s = '';
  for (const b of bytes) {
    s += b.toString(16).padStart(2, '0');
  }
  return s;
}

/** A u64 (BigInt) as 16 lowercase hex digits. */
export function u64Hex(v) {
  return (BigInt(v) & U64_MASK).toString(16).padStart(16, '0');
}
