// The page's encoders against the vectors the C++ encoders reproduce
// (tests/protocol/shared_vectors_test.cpp): byte for byte, and the page's status checks
// accept every status vector with the values it describes.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';

import { EXAMPLE_KEY, REPO_DIR, hexToBytes, loadInputVectors, loadStatusVectors,
         webcrypto } from './helpers.mjs';
import { operatorPacketProblem } from './reference_decoder.mjs';
import { HmacAuth, ProtocolStatus, STATUS_BYTES, STATUS_MAGIC, checkFrame,
         decodeStatusPayload, encodeOperatorInput, encodeStatus, readHeader,
         toHex } from '../www/packet.js';
import { OperatorSession, StatusVerdict } from '../www/session.js';

const inputs = loadInputVectors();
const statuses = loadStatusVectors();
const f32 = Math.fround;

test('there are enough shared vectors', () => {
  assert.ok(inputs.length >= 8, `${inputs.length} operator-input vectors`);
  assert.ok(statuses.length >= 4, `${statuses.length} status vectors`);
  assert.ok(statuses.some((v) => v.status.minimap.count === 72), 'a full mini-map');
});

for (const v of inputs) {
  test(`operator input vector ${v.name} (line ${v.line}): the page's bytes are the C++'s`, async () => {
    const auth = await HmacAuth.create(v.key, webcrypto);
    const r = await encodeOperatorInput(v.input, v.header, auth);
    assert.equal(r.status, ProtocolStatus.OK);
    assert.equal(toHex(r.bytes), toHex(v.packet));
    assert.equal(operatorPacketProblem(v.packet), null);
    assert.ok(await auth.verify(v.packet.subarray(0, 168), v.packet.subarray(168)));
  });
}

for (const v of statuses) {
  test(`status vector ${v.name} (line ${v.line}): the page's bytes are the C++'s, and it accepts them`, async () => {
    const auth = await HmacAuth.create(v.key, webcrypto);
    const r = await encodeStatus(v.status, v.header, auth);
    assert.equal(r.status, ProtocolStatus.OK);
    assert.equal(toHex(r.bytes), toHex(v.packet));

    assert.equal(checkFrame(v.packet, STATUS_MAGIC, STATUS_BYTES), ProtocolStatus.OK);
    assert.deepEqual(readHeader(v.packet),
                     { flags: 0, ...v.header });
    const session = new OperatorSession(auth, v.header.peer);
    const got = await session.acceptStatus(v.packet, 0n);
    assert.equal(got.verdict, StatusVerdict.REBOUND);
    assert.equal(session.robotNonce, v.header.sessionId);
    const w = v.status;
    const s = got.status;
    assert.equal(s.tick, w.tick);
    for (const side of [0, 1]) {
      assert.deepEqual(s.arms[side], { ...w.arms[side], extensionM: f32(w.arms[side].extensionM) });
    }
    assert.equal(s.torsoLiftM, f32(w.torsoLiftM));
    assert.equal(s.torsoFraction, f32(w.torsoFraction));
    assert.equal(s.remainingS, f32(w.remainingS));
    assert.equal(s.limitsHit, w.limitsHit);
    assert.equal(s.inputFlags, w.inputFlags);
    assert.equal(s.dampingActive, w.dampingActive);
    assert.equal(s.hasTimeLimit, w.hasTimeLimit);
    assert.equal(s.guardActive, w.guardActive);
    assert.equal(s.estop, w.estop);
    assert.equal(s.minimap.proximity, w.minimap.proximity);
    assert.equal(s.minimap.minDistanceM, f32(w.minimap.minDistanceM));
    assert.deepEqual(s.minimap.points, w.minimap.points.map(([x, y]) => [f32(x), f32(y)]));
    assert.deepEqual(decodeStatusPayload(v.packet), s);
  });
}

// The vector named doc_example is docs/protocol.md's example packet, dumped there.
test('the doc_example vector is the example packet of docs/protocol.md', () => {
  const doc = readFileSync(path.join(REPO_DIR, 'docs', 'protocol.md'), 'utf8');
  const dump = (name) => {
    const m = doc.match(new RegExp(`<!-- example-${name}:begin -->([\\s\\S]*?)<!-- example-${name}:end -->`));
    assert.ok(m, `the ${name} dump`);
    return m[1].split('\n').filter((l) => l.includes(':'))
      .map((l) => l.split(':')[1].trim().split(/\s+/).join('')).join('');
  };
  const v = inputs.find((x) => x.name === 'doc_example');
  assert.ok(v);
  assert.equal(toHex(v.key), dump('key'));
  assert.equal(toHex(v.key), toHex(EXAMPLE_KEY));
  assert.equal(toHex(v.packet), dump('packet'));
  assert.equal(toHex(v.packet.subarray(168)), dump('tag'));
  assert.equal(dump('packet').length, 368);
  assert.deepEqual(hexToBytes(dump('tag')).length, 16);
});
