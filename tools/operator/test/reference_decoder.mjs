// An independent reading of the operator-input packet, written from the layout tables of
// docs/protocol.md ("Operator-input packet", "Header", "Rules common to both packets"), not
// from the page's packet.js or sanitize.js: the tests hold every packet the page can emit to
// what the robot's decoder accepts (its checks 1, 2 and 8; the tag and sessions are the
// session tests' business).

const f32ok = (v, lo, hi) => Number.isFinite(v) && v >= lo && v <= hi;
const MAX_POS = Math.fround(100);
const MAX_Q = Math.fround(1.01);

/** null when the robot's decoder would accept the packet's frame and payload, else the
 *  reason (a short string). */
export function operatorPacketProblem(bytes) {
  if (!(bytes instanceof Uint8Array)) return 'not bytes';
  if (bytes.length !== 184) return `size ${bytes.length}`;
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (String.fromCharCode(...bytes.subarray(0, 4)) !== 'TOPI') return 'magic';
  if (dv.getUint8(4) !== 2) return 'version';
  if ((dv.getUint8(5) & 0xfe) !== 0) return 'header flags beyond bit 0';
  if (dv.getUint16(6, true) !== 184) return 'length field';
  if (dv.getUint8(40) > 1) return 'device';
  if ((dv.getUint8(41) & 0xfe) !== 0) return 'head flags beyond bit 0';
  if (dv.getUint16(42, true) !== 0) return 'reserved u16';
  const pose = (at, what) => {
    for (let i = 0; i < 3; ++i) {
      if (!f32ok(dv.getFloat32(at + 4 * i, true), -MAX_POS, MAX_POS)) return `${what} position ${i}`;
    }
    for (let i = 0; i < 4; ++i) {
      if (!f32ok(dv.getFloat32(at + 12 + 4 * i, true), -MAX_Q, MAX_Q)) return `${what} quaternion ${i}`;
    }
    return null;
  };
  const head = pose(44, 'head');
  if (head) return head;
  for (const [at, what] of [[72, 'left'], [120, 'right']]) {
    const p = pose(at, what);
    if (p) return p;
    if (!f32ok(dv.getFloat32(at + 28, true), 0, 1)) return `${what} grip`;
    if (!f32ok(dv.getFloat32(at + 32, true), 0, 1)) return `${what} trigger`;
    if (!f32ok(dv.getFloat32(at + 36, true), -1, 1)) return `${what} pad x`;
    if (!f32ok(dv.getFloat32(at + 40, true), -1, 1)) return `${what} pad y`;
    if ((dv.getUint8(at + 44) & 0xf8) !== 0) return `${what} buttons beyond bit 2`;
    for (let i = 0; i < 3; ++i) {
      if (dv.getUint8(at + 45 + i) !== 0) return `${what} reserved byte ${i}`;
    }
  }
  return null;
}
