// Whatever a runtime, the keyboard or a bug hands the page, the packet it sends passes the
// robot's decoder: random garbage (seeded), NaN, +-Inf, huge values, wrong types, missing
// fields and non-unit quaternions, each sanitized and encoded, then read by an independent
// decoder written from docs/protocol.md (reference_decoder.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLE_KEY, prng, webcrypto } from './helpers.mjs';
import { operatorPacketProblem } from './reference_decoder.mjs';
import { HmacAuth, encodeOperatorInput, operatorInputInRange } from '../www/packet.js';
import { sanitizeInput } from '../www/sanitize.js';

const auth = await HmacAuth.create(EXAMPLE_KEY, webcrypto);
const header = { sessionId: 1n, counter: 1n, timestampNs: 0n, peer: 2n };

const SPECIALS = [NaN, Infinity, -Infinity, 1e300, -1e300, 3.5e38, -3.5e38, 1e-45, -1e-46,
                  -0, 0, 1, -1, 1.0000001, -1.0000001, 1.01, 1.0100001, -1.0100001, 100,
                  100.00001, -100.00001, 100.000004, 1e39, Number.MAX_VALUE,
                  Number.MIN_VALUE, 0.9999999999, undefined, null, '1', true, {}, []];

function garbageNumber(rnd) {
  const r = rnd();
  if (r < 0.35) return SPECIALS[Math.floor(rnd() * SPECIALS.length)];
  if (r < 0.6) return (rnd() - 0.5) * 4;                    // near the ranges' edges
  if (r < 0.8) return (rnd() - 0.5) * 400;                  // around +-100 m
  return (rnd() - 0.5) * 10 ** Math.floor(rnd() * 60 - 20); // any magnitude
}

function garbageArray(rnd, n) {
  const r = rnd();
  if (r < 0.05) return undefined;
  if (r < 0.1) return Array.from({ length: Math.floor(rnd() * 6) }, () => garbageNumber(rnd));
  return Array.from({ length: n }, () => garbageNumber(rnd));
}

function garbageBool(rnd) {
  return [true, false, 1, 0, NaN, 'yes', undefined, null][Math.floor(rnd() * 8)];
}

function garbagePose(rnd) {
  return { tracked: garbageBool(rnd), position: garbageArray(rnd, 3),
           orientation: garbageArray(rnd, 4) };
}

function garbageInput(rnd) {
  const hand = () => (rnd() < 0.03 ? undefined : {
    ...garbagePose(rnd), grip: garbageNumber(rnd), trigger: garbageNumber(rnd),
    pad: garbageArray(rnd, 2), menu: garbageBool(rnd), padPressed: garbageBool(rnd),
  });
  return {
    device: [0, 1, 2, -1, 255, NaN, '0', undefined][Math.floor(rnd() * 8)],
    estop: garbageBool(rnd),
    head: rnd() < 0.03 ? undefined : garbagePose(rnd),
    hands: rnd() < 0.03 ? undefined : [hand(), hand()],
  };
}

test('random garbage always sanitizes to a packet the robot decodes', async () => {
  const rnd = prng(20240611);
  let previous = null;
  let untracked = 0;
  for (let i = 0; i < 3000; ++i) {
    const raw = garbageInput(rnd);
    const clean = sanitizeInput(raw, previous);
    assert.ok(operatorInputInRange(clean), `sample ${i}`);
    const r = await encodeOperatorInput(clean, { ...header, counter: BigInt(i + 1) }, auth);
    assert.equal(r.status, 'ok', `sample ${i}`);
    assert.equal(operatorPacketProblem(r.bytes), null, `sample ${i}: ${JSON.stringify(raw)}`);
    untracked += clean.hands.filter((h) => !h.tracked).length;
    previous = clean;
  }
  assert.ok(untracked > 0, 'garbage poses were seen');
});

test('unsanitized garbage is refused by the encoder (never thrown on, never emitted half-valid)', async () => {
  const rnd = prng(7);
  for (let i = 0; i < 500; ++i) {
    const raw = garbageInput(rnd);
    const r = await encodeOperatorInput(raw, header, auth);
    if (r.status === 'ok') {
      assert.equal(operatorPacketProblem(r.bytes), null, `sample ${i}`);
    } else {
      assert.equal(r.status, 'bad_value');
      assert.equal(r.bytes, null);
    }
  }
});

test('a non-finite or out-of-range pose becomes untracked at the origin, identity', () => {
  for (const p of [{ position: [NaN, 0, 0], orientation: [1, 0, 0, 0] },
                   { position: [0, 100.01, 0], orientation: [1, 0, 0, 0] },
                   { position: [0, 0, 0], orientation: [1.02, 0, 0, 0] },
                   { position: [0, 0, 0], orientation: [1, 0, 0, -Infinity] },
                   { position: [0, 0], orientation: [1, 0, 0, 0] }]) {
    const s = sanitizeInput({ head: { tracked: true, ...p } });
    assert.deepEqual(s.head, { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0] });
  }
});

test('non-unit quaternions inside the bound pass unchanged (the core flags them)', () => {
  for (const q of [[0, 0, 0, 0], [1.01, 1.01, 1.01, 1.01], [0.5, 0, 0, 0], [-1.01, 0, 0, 0]]) {
    const s = sanitizeInput({ head: { tracked: true, position: [0, 1, 0], orientation: q } });
    assert.deepEqual(s.head, { tracked: true, position: [0, 1, 0], orientation: q });
  }
});

test('analog values clamp; a non-finite grip or trigger keeps the previous value', () => {
  const raw = (grip, trigger, pad) => ({ hands: [{ grip, trigger, pad }, {}] });
  let s = sanitizeInput(raw(2, -3, [5, -1e9]));
  assert.deepEqual([s.hands[0].grip, s.hands[0].trigger, s.hands[0].pad], [1, 0, [1, -1]]);
  s = sanitizeInput(raw(0.75, 0.25, [0.5, 0.5]), null);
  const next = sanitizeInput(raw(NaN, Infinity, [NaN, -Infinity]), s);
  assert.deepEqual([next.hands[0].grip, next.hands[0].trigger, next.hands[0].pad],
                   [0.75, 0.25, [0, 0]]);
  assert.deepEqual([next.hands[1].grip, next.hands[1].trigger], [0, 0]);
});

test('device, e-stop and buttons', () => {
  assert.equal(sanitizeInput({ device: 0 }).device, 0);
  for (const d of [1, 2, -1, NaN, '0', undefined]) {
    assert.equal(sanitizeInput({ device: d }).device, 1);
  }
  assert.equal(sanitizeInput({ estop: 1 }).estop, true);
  assert.equal(sanitizeInput({ estop: 'stop' }).estop, true);
  assert.equal(sanitizeInput({}).estop, false);
  const h = sanitizeInput({ hands: [{ menu: 'yes', padPressed: 1 }, { menu: true }] }).hands;
  assert.deepEqual([h[0].menu, h[0].padPressed, h[1].menu, h[1].padPressed],
                   [false, true, true, false]);
});
