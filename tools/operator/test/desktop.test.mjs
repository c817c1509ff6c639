// The desktop rig: the documented key map moves each hand and the head, holds grip,
// trigger, menu and pads, toggles tracking, latches the page's e-stop; a standard gamepad
// drives the same raw fields; and what it produces always encodes once sanitized.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { DesktopRig, KEYMAP, MOVE_MPS, START_POSES, TURN_RADPS, firstStandardGamepad, isMapped,
         rotateAboutStageAxis } from '../www/desktop.js';
import { sanitizeInput } from '../www/sanitize.js';
import { operatorInputInRange } from '../www/packet.js';

const close = (a, b, eps = 1e-9) => a.every((v, i) => Math.abs(v - b[i]) < eps);

function held(rig, codes, seconds) {
  codes.forEach((c) => rig.keyDown(c));
  let out = null;
  for (let i = 0; i < Math.round(seconds * 100); ++i) {
    out = rig.step(0.01);
  }
  codes.forEach((c) => rig.keyUp(c));
  return out;
}

test('the start: device 1, head and hands at their start poses, tracked, nothing pressed', () => {
  const s = new DesktopRig().step(0.01);
  assert.equal(s.device, 1);
  assert.equal(s.estop, false);
  assert.deepEqual(s.head, { tracked: true, ...START_POSES.head });
  assert.deepEqual(s.hands[1], { tracked: true, ...START_POSES.right, grip: 0, trigger: 0,
                                 pad: [0, 0], menu: false, padPressed: false });
});

test('W / I move a hand forward (-z), D / L right, E / O up, each at MOVE_MPS', () => {
  const rig = new DesktopRig();
  let s = held(rig, ['KeyW'], 1);
  assert.ok(close(s.hands[0].position, [-0.25, 1, -0.5 - MOVE_MPS]));
  assert.ok(close(s.hands[1].position, START_POSES.right.position), 'the other hand stays');
  s = held(rig, ['KeyL', 'KeyO'], 0.5);
  assert.ok(close(s.hands[1].position, [0.25 + MOVE_MPS / 2, 1 + MOVE_MPS / 2, -0.5]));
});

test('Shift turns instead: A yaws left about +y, S pitches up about +x, Q rolls left about +z', () => {
  const rig = new DesktopRig();
  const s = held(rig, ['ShiftLeft', 'KeyA'], 0.5);
  const want = rotateAboutStageAxis([1, 0, 0, 0], 1, TURN_RADPS * 0.5);
  assert.ok(close(s.hands[0].orientation, want, 1e-9));
  assert.ok(want[2] > 0, 'a positive rotation about y');
  assert.ok(close(s.hands[0].position, START_POSES.left.position), 'no translation');
  const p = held(new DesktopRig(), ['ShiftRight', 'KeyK'], 0.25).hands[1].orientation;
  assert.ok(p[1] > 0 && Math.abs(p[2]) < 1e-12, 'pitch up: about +x');
  const r = held(new DesktopRig(), ['ShiftLeft', 'KeyQ'], 0.25).hands[0].orientation;
  assert.ok(r[3] > 0, 'roll left: about +z');
  const head = held(new DesktopRig(), ['KeyZ'], 0.25).head.orientation;
  assert.ok(head[2] > 0, 'Z turns the head left');
});

test('grip, trigger, menu and stick click are held; pads from arrows and the Home block', () => {
  const rig = new DesktopRig();
  ['KeyR', 'KeyH', 'KeyM', 'KeyV', 'ArrowUp', 'ArrowRight', 'End'].forEach((c) => rig.keyDown(c));
  const s = rig.step(0.01);
  assert.deepEqual([s.hands[0].grip, s.hands[0].trigger, s.hands[0].menu, s.hands[0].padPressed],
                   [1, 0, false, true]);
  assert.deepEqual([s.hands[1].grip, s.hands[1].trigger, s.hands[1].menu, s.hands[1].padPressed],
                   [0, 1, true, false]);
  assert.ok(close(s.hands[0].pad, [Math.SQRT1_2, Math.SQRT1_2]), 'a diagonal stays in the disc');
  assert.deepEqual(s.hands[1].pad, [0, -1]);
  rig.releaseAll();
  const after = rig.step(0.01);
  assert.deepEqual([after.hands[0].grip, after.hands[1].trigger, after.hands[1].pad],
                   [0, 0, [0, 0]]);
});

test('1 / 2 / 3 toggle tracking; 0 puts every pose back', () => {
  const rig = new DesktopRig();
  held(rig, ['KeyW'], 0.2);
  rig.keyDown('Digit2');
  rig.keyDown('Digit2');  // a key held down repeats: toggles once
  rig.keyDown('Digit3');
  let s = rig.step(0.01);
  assert.deepEqual([s.hands[0].tracked, s.hands[1].tracked, s.head.tracked], [true, false, false]);
  rig.keyUp('Digit2');
  rig.keyDown('Digit0');
  s = rig.step(0.01);
  assert.deepEqual(s.hands[0].position, START_POSES.left.position);
  assert.equal(s.hands[1].tracked, true);
});

test('Space latches the page\'s e-stop until Enter', () => {
  const rig = new DesktopRig();
  rig.keyDown('Space');
  rig.keyUp('Space');
  assert.equal(rig.step(0.01).estop, true);
  assert.equal(rig.step(0.01).estop, true, 'still sent after the key is up');
  rig.keyDown('Enter');
  assert.equal(rig.step(0.01).estop, false);
  rig.setEstop(true);
  assert.equal(rig.step(0.01).estop, true);
});

test('a standard gamepad: sticks, analog triggers, bumpers as grips, View / Menu, stick clicks', () => {
  const b = (v) => ({ pressed: v > 0.5, value: v });
  const buttons = Array.from({ length: 17 }, () => b(0));
  buttons[4] = b(1);    // LB: left grip
  buttons[7] = b(0.3);  // RT
  buttons[9] = b(1);    // Menu: right menu
  buttons[10] = b(1);   // L3
  const gp = { connected: true, mapping: 'standard', buttons, axes: [0.5, -1, -0.25, 0.5] };
  assert.equal(firstStandardGamepad([null, { connected: true, mapping: '' }, gp]), gp);
  const s = new DesktopRig().step(0.01, gp);
  assert.deepEqual(s.hands[0].pad, [0.5, 1], 'stick up is pad up');
  assert.deepEqual(s.hands[1].pad, [-0.25, -0.5]);
  assert.deepEqual([s.hands[0].grip, s.hands[0].padPressed, s.hands[0].menu], [1, true, false]);
  assert.deepEqual([s.hands[1].trigger, s.hands[1].menu, s.hands[1].grip], [0.3, true, 0]);
});

test('the key map is what the rig handles; everything it makes encodes', () => {
  assert.ok(isMapped('KeyW') && isMapped('Numpad8') && isMapped('Space') && isMapped('ShiftLeft'));
  assert.ok(!isMapped('KeyP') && !isMapped('Tab'));
  const rig = new DesktopRig();
  const codes = [...new Set(KEYMAP.hands.flatMap((k) => Object.values(k).flat()))];
  for (let i = 0; i < 2000; ++i) {
    rig.keyDown(codes[(i * 7) % codes.length]);
    if (i % 3 === 0) rig.keyUp(codes[(i * 5) % codes.length]);
    const s = sanitizeInput(rig.step(0.05));
    assert.ok(operatorInputInRange(s));
  }
});
