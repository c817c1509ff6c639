// The page's WebSocket link with a stand-in WebSocket and a clock the test moves: the URL and
// subprotocol, one packet per send, statuses and camera frames only through the session's
// checks, the robot's rejection reports, the "no status while sending" warning, the refused
// second operator (close 4001 and its reason), reconnection, unknown messages ignored.

import { beforeEach, describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { EXAMPLE_KEY, loadStatusVectors, webcrypto } from './helpers.mjs';
import { HmacAuth, encodeStatus, readHeader } from '../www/packet.js';
import { CameraFormat, encodeCameraFrame } from '../www/camera.js';
import { OperatorSession } from '../www/session.js';
import { LATE_MESSAGE, LINK_SUBPROTOCOL, Link, LinkState, REJECTED_MESSAGE, linkUrl } from '../www/link.js';
import { sanitizeInput } from '../www/sanitize.js';

const SESSION = 0x1111222233334444n;
const NONCE = 0x5555666677778888n;
const auth = await HmacAuth.create(EXAMPLE_KEY, webcrypto);
const sample = loadStatusVectors().find((v) => v.name === 'sample').status;
const input = sanitizeInput({ head: { tracked: true, position: [0, 1.6, 0], orientation: [1, 0, 0, 0] } });

class FakeWebSocket {
  static all = [];
  constructor(url, protocol) {
    this.url = url;
    this.protocol = protocol;
    this.sent = [];
    this.bufferedAmount = 0;
    this.closed = null;
    this.readyState = 0;
    FakeWebSocket.all.push(this);
  }
  send(b) { this.sent.push(b); }
  close(code, reason) { this.closed = [code, reason]; }
  // The robot's side:
  open() { this.readyState = 1; this.onopen?.({}); }
  message(data) { this.onmessage?.({ data }); }
  closing() { this.readyState = 2; }  // the robot's close frame arrived; onclose not yet
  shut(code, reason = '') { this.readyState = 3; this.onclose?.({ code, reason }); }
}


let now = 0;
let statuses = [];
let frames = [];
function makeLink() {
  FakeWebSocket.all = [];
  statuses = [];
  frames = [];
  now = 1000;
  const session = new OperatorSession(auth, SESSION);
  const link = new Link(session, {
    url: 'wss://robot:8443/link', WebSocketImpl: FakeWebSocket, nowMs: () => now,
    nowNs: () => BigInt(now) * 1000000n,
    onStatus: (s, v) => statuses.push([s.tick, v]), onCamera: (f) => frames.push(f.counter),
  });
  return { link, session };
}

async function statusBytes(counter, tick = 1) {
  return (await encodeStatus({ ...sample, tick }, { sessionId: NONCE, counter,
                                                    timestampNs: BigInt(now) * 1000000n,
                                                    peer: SESSION }, auth)).bytes;
}

test('the URL follows the page: wss for https, ws for http, same host and port', () => {
  assert.equal(linkUrl({ protocol: 'https:', host: '192.0.2.7:8443' }), 'wss://192.0.2.7:8443/link');
  assert.equal(linkUrl({ protocol: 'http:', host: '127.0.0.1:8080' }), 'ws://127.0.0.1:8080/link');
});

describe('Link', () => {
  let link;
  let ws;
  beforeEach(() => {
    ({ link } = makeLink());
    link.connect();
    ws = FakeWebSocket.all[0];
  });

  test('opens with the subprotocol and binary frames as ArrayBuffer; sends only when open', async () => {
    assert.equal(ws.url, 'wss://robot:8443/link');
    assert.equal(ws.protocol, LINK_SUBPROTOCOL);
    assert.equal(ws.binaryType, 'arraybuffer');
    assert.equal(link.view().state, LinkState.CONNECTING);
    assert.equal(await link.sendInput(input), false);
    ws.open();
    assert.equal(await link.sendInput(input), true);
    assert.equal(await link.sendInput(input), true);
    assert.equal(ws.sent.length, 2);
    assert.equal(ws.sent[1].length, 184);
    assert.equal(readHeader(ws.sent[1]).counter, 2n);
    assert.equal(link.lastPacket(), ws.sent[1]);
    assert.equal(link.counters().sent, 2);
  });

  test('a socket already closing is not sent to', async () => {
    ws.open();
    ws.closing();
    assert.equal(await link.sendInput(input), false);
    assert.equal(ws.sent.length, 0);
  });

  test('a backed-up socket drops packets instead of queueing stale ones', async () => {
    ws.open();
    ws.bufferedAmount = 1 << 20;
    assert.equal(await link.sendInput(input), false);
    assert.equal(link.counters().dropped, 1);
  });

  test('statuses pass the session checks; the nonce binds the next packets', async () => {
    ws.open();
    ws.message((await statusBytes(1n, 7)).buffer);
    ws.message((await statusBytes(1n, 8)).buffer);  // a replay
    const forged = await statusBytes(2n, 9);
    forged[200] ^= 0xff;
    ws.message(forged.buffer);
    await link.whenIdle();
    assert.deepEqual(statuses, [[7, 'rebound']]);
    await link.sendInput(input);
    assert.equal(readHeader(ws.sent[0]).peer, NONCE);
    assert.equal(link.counters().status.replayed, 1);
    assert.equal(link.counters().status.bad_tag, 1);
  });

  test('camera frames are shown only once the session accepts them', async () => {
    ws.open();
    const frame = (c) => encodeCameraFrame(CameraFormat.JPEG, 2, 2, Uint8Array.of(0xff, 0xd8, 0xff),
                                           { sessionId: NONCE, counter: c, timestampNs: 0n,
                                             peer: SESSION }, auth);
    ws.message((await frame(1n)).buffer);  // before any status: unbound
    await link.whenIdle();
    ws.message((await statusBytes(1n)).buffer);
    await link.whenIdle();
    ws.message((await frame(2n)).buffer);
    await link.whenIdle();
    assert.deepEqual(frames, [2n]);
  });

  test('the robot\'s bad_tag report shows "wrong key?" for a while', async () => {
    ws.open();
    await link.sendInput(input);
    ws.message(JSON.stringify({ type: 'link', rejected: 12, verdict: 'bad_tag' }));
    assert.equal(link.view().warning, REJECTED_MESSAGE);
    assert.deepEqual(link.view().rejected, { count: 12, verdict: 'bad_tag' });
    now += 3000;
    assert.equal(link.view().rejected, null, 'reports come each second while it lasts');
    ws.message(JSON.stringify({ type: 'link', rejected: 3, verdict: 'stale' }));
    assert.equal(link.view().warning, 'the robot rejects our packets (stale)');
  });

  test('genuine statuses that arrive too late say the page is slow, not the key wrong', async () => {
    ws.open();
    await link.sendInput(input);
    ws.message((await statusBytes(1n)).buffer);  // the freshness baseline
    await link.whenIdle();
    assert.equal(link.view().warning, null);
    // From now on every status is read 1.2 s after the robot stamped it.
    for (let c = 2n; c < 6n; ++c) {
      const late = await statusBytes(c);
      now += 300;
      await link.sendInput(input);
      ws.message(late.buffer);
      await link.whenIdle();
    }
    now += 1;
    assert.ok(link.view().statusAgeMs >= 1000);
    assert.equal(link.view().warning, LATE_MESSAGE);
    now += 1100;
    await link.sendInput(input);
    assert.equal(link.view().warning, REJECTED_MESSAGE, 'and no status at all is the key again');
  });

  test('no status for a second while sending shows the same warning', async () => {
    ws.open();
    await link.sendInput(input);
    now += 500;
    assert.equal(link.view().warning, null);
    now += 600;
    await link.sendInput(input);
    assert.equal(link.view().warning, REJECTED_MESSAGE);
    ws.message((await statusBytes(1n)).buffer);
    await link.whenIdle();
    assert.equal(link.view().warning, null);
    assert.equal(link.view().statusAgeMs, 0);
    now += 1200;
    assert.equal(link.view().warning, null, 'not sending (XR paused, hidden tab): no claim');
  });

  test('a refused second operator shows the close reason and does not retry by itself', () => {
    ws.open();
    ws.shut(4001, 'another operator is connected');
    const v = link.view();
    assert.equal(v.state, LinkState.REFUSED);
    assert.equal(v.closeCode, 4001);
    assert.equal(v.warning, 'refused by the robot: another operator is connected');
    now += 60000;
    link.check(now);
    assert.equal(FakeWebSocket.all.length, 1);
    link.reconnect();
    assert.equal(FakeWebSocket.all.length, 2);
    assert.equal(link.view().state, LinkState.CONNECTING);
  });

  test('any other close reconnects after a second; a stale socket\'s events are ignored', () => {
    ws.open();
    ws.shut(1006);
    assert.equal(link.view().state, LinkState.CLOSED);
    assert.match(link.view().warning, /link closed \(1006\)/);
    link.check(now + 999);
    assert.equal(FakeWebSocket.all.length, 1);
    link.check(now + 1000);
    assert.equal(FakeWebSocket.all.length, 2);
    ws.open();  // the old socket
    assert.equal(link.view().state, LinkState.CONNECTING);
  });

  test('unknown messages are ignored', async () => {
    ws.open();
    ws.message('not json');
    ws.message(JSON.stringify({ type: 'weather', sunny: true }));
    ws.message(JSON.stringify([1, 2]));
    ws.message(Uint8Array.of(1, 2, 3, 4, 5).buffer);
    ws.message(new ArrayBuffer(0));
    await link.whenIdle();
    assert.equal(link.counters().ignored, 5);
    assert.equal(link.view().warning, null);
    assert.deepEqual(statuses, []);
  });

  test('close() closes the socket normally and stays closed', () => {
    ws.open();
    link.close();
    assert.deepEqual(ws.closed, [1000, 'operator page closed']);
    assert.equal(link.view().state, LinkState.IDLE);
    link.check(now + 10000);
    assert.equal(FakeWebSocket.all.length, 1);
  });
});
