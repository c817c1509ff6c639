// The robot's camera frames on the page's WebSocket (robot -> page, binary, magic "TOPC"):
//   0  4 ASCII "TOPC"            4  u8 version = 2      5  u8 format: 1 JPEG, 2 PNG
//   6  u16 reserved = 0          8  u32 total length, tag included
//   12 u64 session (robot nonce) 20 u64 counter        28 u64 timestamp_ns
//   36 u64 peer (operator session)                      44 u16 width   46 u16 height
//   48 the image's bytes ...     last 16: HMAC-SHA-256/128 tag over everything before.
// All little-endian. decodeCameraFrame() checks the layout only; session.js's acceptCamera
// checks the tag and the session fields.

import { TAG_BYTES, magic } from './packet.js';

export const CAMERA_MAGIC = magic('TOPC');
export const CAMERA_VERSION = 2;
export const CAMERA_HEADER_BYTES = 48;
export const CameraFormat = Object.freeze({ JPEG: 1, PNG: 2 });
const MIME = { [CameraFormat.JPEG]: 'image/jpeg', [CameraFormat.PNG]: 'image/png' };

/** True when the first four bytes are "TOPC". */
export function isCameraFrame(bytes) {
  return bytes.length >= 4 &&
         new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === CAMERA_MAGIC;
}

/**
 * The fields of one camera frame, or null when it is not well formed (short, wrong magic
 * or version, unknown format, reserved bits set, length field not the datagram's, no
 * image bytes, zero width or height):
 *   {format, mime, sessionId, counter, timestampNs, peer (BigInt), width, height,
 *    image (a Uint8Array view of the image bytes)}.
 */
export function decodeCameraFrame(bytes) {
  if (bytes.length < CAMERA_HEADER_BYTES + 1 + TAG_BYTES) {
    return null;
  }
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const format = dv.getUint8(5);
  const width = dv.getUint16(44, true);
  const height = dv.getUint16(46, true);
  if (dv.getUint32(0, true) !== CAMERA_MAGIC || dv.getUint8(4) !== CAMERA_VERSION ||
      MIME[format] === undefined || dv.getUint16(6, true) !== 0 ||
      dv.getUint32(8, true) !== bytes.length || width === 0 || height === 0) {
    return null;
  }
  return {
    format,
    mime: MIME[format],
    sessionId: dv.getBigUint64(12, true),
    counter: dv.getBigUint64(20, true),
    timestampNs: dv.getBigUint64(28, true),
    peer: dv.getBigUint64(36, true),
    width,
    height,
    image: bytes.subarray(CAMERA_HEADER_BYTES, bytes.length - TAG_BYTES),
  };
}

/**
 * Builds a tagged camera frame: what the robot sends (for the tests and a stand-in robot).
 * h = {sessionId, counter, timestampNs, peer}; image: Uint8Array; auth: an HmacAuth.
 */
export async function encodeCameraFrame(format, width, height, image, h, auth) {
  const n = CAMERA_HEADER_BYTES + image.length + TAG_BYTES;
  const bytes = new Uint8Array(n);
  const dv = new DataView(bytes.buffer);
  dv.setUint32(0, CAMERA_MAGIC, true);
  dv.setUint8(4, CAMERA_VERSION);
  dv.setUint8(5, format);
  dv.setUint32(8, n, true);
  dv.setBigUint64(12, BigInt.asUintN(64, BigInt(h.sessionId)), true);
  dv.setBigUint64(20, BigInt.asUintN(64, BigInt(h.counter)), true);
  dv.setBigUint64(28, BigInt.asUintN(64, BigInt(h.timestampNs)), true);
  dv.setBigUint64(36, BigInt.asUintN(64, BigInt(h.peer)), true);
  dv.setUint16(44, width, true);
  dv.setUint16(46, height, true);
  bytes.set(image, CAMERA_HEADER_BYTES);
  bytes.set(await auth.tag(bytes.subarray(0, n - TAG_BYTES)), n - TAG_BYTES);
  return bytes;
}
