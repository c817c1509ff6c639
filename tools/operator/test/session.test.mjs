// The page's operator session against OperatorSender's rules (operator_sender.hpp,
// docs/protocol.md "Sessions, nonces and the handshake"): numbering and binding of its
// packets, and every check on the robot's statuses and camera frames.

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLE_KEY, loadStatusVectors, webcrypto } from './helpers.mjs';
import { HmacAuth, STATUS_BYTES, encodeStatus, readHeader } from '../www/packet.js';
import { CameraFormat, decodeCameraFrame, encodeCameraFrame } from '../www/camera.js';
import { CameraVerdict, Freshness, OperatorSession, ReplayWindow, StatusVerdict,
         randomSessionId } from '../www/session.js';

const SESSION = 0x0123456789abcdefn;
const NONCE = 0xfedcba9876543210n;
const OTHER_NONCE = 0x7777000011112222n;
const MS = 1000000n;
const auth = await HmacAuth.create(EXAMPLE_KEY, webcrypto);
const otherAuth = await HmacAuth.create(Uint8Array.from({ length: 32 }, (_, i) => 255 - i),
                                        webcrypto);
const sample = loadStatusVectors().find((v) => v.name === 'sample').status;

function input() {
  const hand = (x) => ({ tracked: true, position: [x, 1, -0.5], orientation: [1, 0, 0, 0],
                         grip: 0, trigger: 0, pad: [0, 0], menu: false, padPressed: false });
  return { device: 1, estop: false,
           head: { tracked: true, position: [0, 1.6, 0], orientation: [1, 0, 0, 0] },
           hands: [hand(-0.25), hand(0.25)] };
}

async function status(nonce, counter, sentNs, { peer = SESSION, a = auth, tick = 42 } = {}) {
  const r = await encodeStatus({ ...sample, tick }, { sessionId: nonce, counter,
                                                     timestampNs: sentNs, peer }, a);
  assert.equal(r.status, 'ok');
  return r.bytes;
}

const newSession = () => new OperatorSession(auth, SESSION);

describe('encode', () => {
  test('counts from 1 and binds to the learned nonce', async () => {
    const s = newSession();
    let r = await s.encode(input(), 1000n);
    let h = readHeader(r.bytes);
    assert.deepEqual(h, { flags: 0, sessionId: SESSION, counter: 1n, timestampNs: 1000n, peer: 0n });
    assert.equal((await s.acceptStatus(await status(NONCE, 1n, 0n), 0n)).verdict,
                 StatusVerdict.REBOUND);
    r = await s.encode({ ...input(), estop: true }, 2000n);
    h = readHeader(r.bytes);
    assert.deepEqual(h, { flags: 1, sessionId: SESSION, counter: 2n, timestampNs: 2000n, peer: NONCE });
  });

  test('a refused input does not advance the counter', async () => {
    const s = newSession();
    const bad = input();
    bad.hands[0].grip = NaN;
    assert.deepEqual(await s.encode(bad, 1n), { status: 'bad_value', bytes: null });
    assert.equal(s.counter, 0n);
    assert.equal(readHeader((await s.encode(input(), 2n)).bytes).counter, 1n);
  });

  test('overlapping encodes never share a counter', async () => {
    const s = newSession();
    const all = await Promise.all([1n, 2n, 3n, 4n].map((t) => s.encode(input(), t)));
    assert.deepEqual(all.map((r) => readHeader(r.bytes).counter), [1n, 2n, 3n, 4n]);
  });

  test('session ids are random and never 0', () => {
    const ids = new Set(Array.from({ length: 64 }, () => randomSessionId(webcrypto)));
    assert.equal(ids.size, 64);
    assert.ok(![...ids].includes(0n));
    assert.throws(() => new OperatorSession(auth, 0n), RangeError);
  });
});

describe('acceptStatus', () => {
  test('learns the nonce from the first status, then accepts newer ones', async () => {
    const s = newSession();
    const first = await s.acceptStatus(await status(NONCE, 1n, 100n * MS, { tick: 7 }), 100n * MS);
    assert.equal(first.verdict, StatusVerdict.REBOUND);
    assert.equal(first.status.tick, 7);
    assert.equal(s.robotNonce, NONCE);
    const next = await s.acceptStatus(await status(NONCE, 2n, 120n * MS), 120n * MS);
    assert.equal(next.verdict, StatusVerdict.ACCEPTED);
    assert.equal(s.countOf(StatusVerdict.REBOUND), 1);
    assert.equal(s.countOf(StatusVerdict.ACCEPTED), 1);
  });

  test('a forged tag is refused and changes nothing', async () => {
    const s = newSession();
    const forged = await status(NONCE, 1n, 0n, { a: otherAuth });
    assert.deepEqual(await s.acceptStatus(forged, 0n), { verdict: StatusVerdict.BAD_TAG, status: null });
    const flipped = await status(NONCE, 1n, 0n);
    flipped[100] ^= 1;
    assert.equal((await s.acceptStatus(flipped, 0n)).verdict, StatusVerdict.BAD_TAG);
    assert.equal(s.robotNonce, 0n);
    assert.equal(s.countOf(StatusVerdict.BAD_TAG), 2);
  });

  test('an authentic status answering another operator session is wrong_peer', async () => {
    const s = newSession();
    const r = await s.acceptStatus(await status(NONCE, 1n, 0n, { peer: SESSION + 1n }), 0n);
    assert.equal(r.verdict, StatusVerdict.WRONG_PEER);
    assert.equal(s.robotNonce, 0n);
  });

  test('robot session 0 is old_session, before and after binding', async () => {
    const s = newSession();
    assert.equal((await s.acceptStatus(await status(0n, 1n, 0n), 0n)).verdict,
                 StatusVerdict.OLD_SESSION);
    await s.acceptStatus(await status(NONCE, 1n, 0n), 0n);
    assert.equal((await s.acceptStatus(await status(0n, 5n, 0n), 0n)).verdict,
                 StatusVerdict.OLD_SESSION);
    assert.equal(s.robotNonce, NONCE);
  });

  test('a replayed status is refused; a reordered one is late, then replayed', async () => {
    const s = newSession();
    const one = await status(NONCE, 1n, 0n);
    const three = await status(NONCE, 3n, 0n);
    const two = await status(NONCE, 2n, 0n);
    assert.equal((await s.acceptStatus(one, 0n)).verdict, StatusVerdict.REBOUND);
    assert.equal((await s.acceptStatus(three, 0n)).verdict, StatusVerdict.ACCEPTED);
    assert.equal((await s.acceptStatus(three, 0n)).verdict, StatusVerdict.REPLAYED);
    assert.equal((await s.acceptStatus(one, 0n)).verdict, StatusVerdict.REPLAYED);
    assert.equal((await s.acceptStatus(two, 0n)).verdict, StatusVerdict.LATE);
    assert.equal((await s.acceptStatus(two, 0n)).verdict, StatusVerdict.REPLAYED);
  });

  test('a first status with counter 0 is replayed', async () => {
    const s = newSession();
    assert.equal((await s.acceptStatus(await status(NONCE, 0n, 0n), 0n)).verdict,
                 StatusVerdict.REPLAYED);
  });

  test('a new robot nonce rebinds; the old one is never taken back', async () => {
    const s = newSession();
    const oldOne = await status(NONCE, 50n, 0n);
    await s.acceptStatus(await status(NONCE, 1n, 0n), 0n);
    const r = await s.acceptStatus(await status(OTHER_NONCE, 1n, 0n), 0n);
    assert.equal(r.verdict, StatusVerdict.REBOUND);
    assert.equal(s.robotNonce, OTHER_NONCE);
    assert.equal(readHeader((await s.encode(input(), 1n)).bytes).peer, OTHER_NONCE);
    // A status of the robot session left, even newer than anything seen, cannot pull it back.
    assert.equal((await s.acceptStatus(oldOne, 0n)).verdict, StatusVerdict.OLD_SESSION);
    assert.equal(s.robotNonce, OTHER_NONCE);
    // The window starts over with the new session: its counter 1 was new.
    assert.equal((await s.acceptStatus(await status(OTHER_NONCE, 2n, 0n), 0n)).verdict,
                 StatusVerdict.ACCEPTED);
  });

  test('remembers the last four robot nonces it left, not a fifth', async () => {
    const s = newSession();
    const nonces = [11n, 12n, 13n, 14n, 15n, 16n];
    for (const n of nonces) {
      assert.equal((await s.acceptStatus(await status(n, 1n, 0n), 0n)).verdict, StatusVerdict.REBOUND);
    }
    // Left: 11..15; the ring of four holds 12..15.
    for (const n of [12n, 13n, 14n, 15n]) {
      assert.equal((await s.acceptStatus(await status(n, 9n, 0n), 0n)).verdict,
                   StatusVerdict.OLD_SESSION);
    }
    assert.equal((await s.acceptStatus(await status(11n, 9n, 0n), 0n)).verdict,
                 StatusVerdict.REBOUND);
  });

  test('a status delayed beyond 100 ms is stale; the drift allowance is 1000 ppm', async () => {
    const s = newSession();
    // Robot clock at 5 s when the page's is 1 s: offsets are what count, not origins.
    await s.acceptStatus(await status(NONCE, 1n, 5000n * MS), 1000n * MS);
    assert.equal((await s.acceptStatus(await status(NONCE, 2n, 5020n * MS), 1020n * MS)).verdict,
                 StatusVerdict.ACCEPTED);
    assert.equal((await s.acceptStatus(await status(NONCE, 3n, 5040n * MS), 1141n * MS)).verdict,
                 StatusVerdict.STALE);
    assert.equal((await s.acceptStatus(await status(NONCE, 4n, 5060n * MS), 1159n * MS)).verdict,
                 StatusVerdict.ACCEPTED, '99 ms behind the baseline: fresh');
  });

  test('frame checks come first, in order', async () => {
    const s = newSession();
    const good = await status(NONCE, 1n, 0n);
    assert.equal((await s.acceptStatus(good.subarray(0, 55), 0n)).verdict, StatusVerdict.TOO_SHORT);
    const magic = good.slice();
    magic[3] = 0x49;  // "TOPI"
    assert.equal((await s.acceptStatus(magic, 0n)).verdict, StatusVerdict.BAD_MAGIC);
    assert.equal((await s.acceptStatus(good.subarray(0, STATUS_BYTES - 1), 0n)).verdict,
                 StatusVerdict.BAD_LENGTH);
    const version = good.slice();
    version[4] = 1;
    assert.equal((await s.acceptStatus(version, 0n)).verdict, StatusVerdict.BAD_VERSION);
    assert.equal(s.robotNonce, 0n);
  });

  test('an authentic status with a value out of range is bad_value and binds nothing', async () => {
    const s = newSession();
    const b = await status(NONCE, 1n, 0n);
    b[85] = 1;  // a reserved byte
    b.set(await auth.tag(b.subarray(0, STATUS_BYTES - 16)), STATUS_BYTES - 16);
    assert.equal((await s.acceptStatus(b, 0n)).verdict, StatusVerdict.BAD_VALUE);
    assert.equal(s.robotNonce, 0n);
    assert.equal((await s.acceptStatus(await status(NONCE, 1n, 0n), 0n)).verdict,
                 StatusVerdict.REBOUND);
  });
});

describe('acceptCamera', () => {
  const png = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 1, 2, 3]);
  const frame = (counter, { nonce = NONCE, peer = SESSION, a = auth } = {}) =>
    encodeCameraFrame(CameraFormat.PNG, 640, 480, png, { sessionId: nonce, counter,
                                                         timestampNs: 5n, peer }, a);

  test('decodes its own layout', async () => {
    const f = decodeCameraFrame(await frame(3n));
    assert.equal(f.mime, 'image/png');
    assert.equal(f.width, 640);
    assert.equal(f.height, 480);
    assert.equal(f.counter, 3n);
    assert.deepEqual([...f.image], [...png]);
  });

  test('only from the bound robot session, answering us, with a good tag, counters rising', async () => {
    const s = newSession();
    assert.equal((await s.acceptCamera(await frame(1n))).verdict, CameraVerdict.UNBOUND);
    await s.acceptStatus(await status(NONCE, 1n, 0n), 0n);
    assert.equal((await s.acceptCamera(await frame(1n))).verdict, CameraVerdict.ACCEPTED);
    assert.equal((await s.acceptCamera(await frame(1n))).verdict, CameraVerdict.REPLAYED);
    assert.equal((await s.acceptCamera(await frame(2n, { a: otherAuth }))).verdict,
                 CameraVerdict.BAD_TAG);
    assert.equal((await s.acceptCamera(await frame(2n, { peer: 9n }))).verdict,
                 CameraVerdict.WRONG_PEER);
    assert.equal((await s.acceptCamera(await frame(2n, { nonce: OTHER_NONCE }))).verdict,
                 CameraVerdict.UNBOUND);
    const ok = await s.acceptCamera(await frame(5n));
    assert.equal(ok.verdict, CameraVerdict.ACCEPTED);
    assert.equal(ok.frame.counter, 5n);
    const broken = await frame(6n);
    broken[4] = 3;  // version
    assert.equal((await s.acceptCamera(broken)).verdict, CameraVerdict.MALFORMED);
    assert.equal((await s.acceptCamera(broken.subarray(0, 60))).verdict, CameraVerdict.MALFORMED);
    assert.deepEqual(s.counts().camera, { accepted: 2, malformed: 2, bad_tag: 1, wrong_peer: 1,
                                          unbound: 2, replayed: 1 });
  });
});

describe('ReplayWindow and Freshness (ports)', () => {
  test('the window slides by gaps and forgets 256 behind', () => {
    const w = new ReplayWindow();
    w.accept(1n);
    w.accept(300n);
    assert.equal(w.classify(300n), 2, 'seen');
    assert.equal(w.classify(45n), 1, '255 behind, unseen: late');
    assert.equal(w.classify(44n), 2, '256 behind: too old to tell');
    assert.equal(w.classify(1n), 2);
    assert.equal(w.classify(0n), 2, 'never sent');
  });

  test('counters far apart and near 2^64', () => {
    const w = new ReplayWindow();
    const top = (1n << 64n) - 1n;
    w.accept(top - 10n);
    assert.equal(w.classify(top), 0);
    assert.equal(w.classify(top - 11n), 1);
    w.accept(top);
    assert.equal(w.classify(top - 10n), 2);
    assert.equal(w.classify(top - 255n), 1);
    assert.equal(w.classify(top - 256n), 2);
  });

  test('freshness works modulo 2^64', () => {
    const f = new Freshness();
    const near = (1n << 64n) - 5n;
    f.accept(near, 10n, 1000n);  // offset wraps
    assert.equal(f.ageNs(near + 0n, 10n, 1000n), 0n);
    assert.equal(f.ageNs(BigInt.asUintN(64, near + 10n), 30n, 1000n), 10n);
  });
});
