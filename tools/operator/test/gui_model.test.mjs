// The panel shows what the simulator's GUI frame shows (host_sim/render_gui.cpp), from the
// status packet: each arm active / paused / homing with its extension warning, the torso
// gauge, the mini-map (red under the red distance), the damping notice, the countdown (red
// under a minute), and the page's link and e-stop lines.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadStatusVectors } from './helpers.mjs';
import { Colors, InputFlag, LimitFlag, countdownText, footprintFromMinimap, guiModel,
         statusWarnings } from '../www/gui_model.js';

const vectors = Object.fromEntries(loadStatusVectors().map((v) => [v.name, v.status]));
const open = { state: 'open', warning: null, statusAgeMs: 20 };
const base = vectors.no_scan;

test('each arm: ACTIVE, PAUSED or HOMING, gripper, reach and the extension warning', () => {
  const m = guiModel(vectors.sample, open);
  assert.deepEqual(m.arms[0], { name: 'LEFT ARM', state: 'ACTIVE', color: Colors.active,
                                line: 'gripper closed   reach 0.63 m', warning: null });
  assert.deepEqual(m.arms[1], { name: 'RIGHT ARM', state: 'HOMING', color: Colors.homing,
                                line: 'gripper open   reach 0.75 m',
                                warning: 'ARM EXTENDED > 0.7 m' });
  assert.equal(guiModel(base, open).arms[0].state, 'PAUSED');
  assert.equal(guiModel(vectors.sample, open, { cfg: { deltaArmM: 0.55 } }).arms[1].warning,
               'ARM EXTENDED > 0.55 m');
});

test('the torso gauge is the lift\'s fraction of its range, with the lift', () => {
  assert.deepEqual(guiModel(vectors.sample, open).torso, { fraction: 0.71875, text: '0.25 m' });
  assert.deepEqual(guiModel(vectors.every_flag, open).torso.fraction, 1);
});

test('the mini-map: points within its range, red zone = footprint + 0.1 m, red when red', () => {
  const red = guiModel(vectors.every_flag, open).minimap;
  assert.equal(red.red, true);
  assert.equal(red.color, Colors.red);
  // (0.35, 0) is the nearest return, 0.05 m from the footprint: the footprint is 0.3 m.
  assert.ok(Math.abs(red.footprintM - 0.3) < 1e-6);
  assert.ok(Math.abs(red.redRadiusM - 0.4) < 1e-6);
  assert.equal(red.text, 'nearest 0.05 m');
  const full = guiModel(vectors.full_minimap, open).minimap;
  assert.equal(full.red, false);
  assert.equal(full.color, Colors.caution);
  assert.ok(full.points.length > 0 && full.points.length < 72, 'far returns are off the map');
  assert.ok(full.points.every(([x, y]) => Math.hypot(x, y) <= 1.5));
  const none = guiModel(base, open).minimap;
  assert.equal(none.text, 'no scan');
  assert.equal(none.color, Colors.noScan);
  assert.equal(none.footprintM, 0.3, 'no returns: the configured footprint');
});

test('footprint from the mini-map only when it can tell', () => {
  assert.equal(footprintFromMinimap({ count: 0, points: [], minDistanceM: 1 }, 0.25), 0.25);
  assert.equal(footprintFromMinimap({ count: 1, points: [[0.3, 0]], minDistanceM: 0 }, 0.25), 0.25,
               'touching: the distance is clamped to 0');
  assert.ok(Math.abs(footprintFromMinimap({ count: 2, points: [[1, 0], [0, -0.5]],
                                            minDistanceM: 0.2 }, 0.25) - 0.3) < 1e-12);
});

test('the countdown: MM:SS rounded up, red under a minute; none without a time limit', () => {
  assert.deepEqual(guiModel(vectors.sample, open).countdown, { text: '04:48', red: false });
  assert.deepEqual(guiModel(vectors.every_flag, open).countdown, { text: '01:00', red: true });
  assert.equal(guiModel(vectors.full_minimap, open).countdown, null);
  assert.equal(countdownText(0), '00:00');
  assert.equal(countdownText(10000), '166:40');
});

test('warnings in the simulator\'s order, then the link\'s and the robot\'s own', () => {
  assert.deepEqual(statusWarnings(vectors.sample), [
    'BASE SLOWED (x0.5)', 'HEAD PAN LIMIT', 'OBSTACLE < 0.1 m', 'OBSTACLE GUARD - base held back',
    'INVALID INPUT - held',
  ]);
  assert.deepEqual(statusWarnings(vectors.every_flag), [
    'INPUT LOST - base stopped', 'CONTROLLER TRACKING LOST', 'BASE SLOWED (x0.5)',
    'HEAD PAN LIMIT', 'HEAD TILT LIMIT', 'ARM CANNOT REACH', 'ARM JOINT LIMIT', 'TORSO AT LIMIT',
    'OBSTACLE < 0.1 m', 'OBSTACLE GUARD - base held back', 'HEADSET TRACKING LOST',
    'INVALID INPUT - held', 'ROBOT STATE LOST - all held',
  ]);
  assert.deepEqual(statusWarnings(base), ['NO LIDAR SCAN']);
  const one = (limitsHit, inputFlags) => statusWarnings({ ...base, limitsHit, inputFlags,
                                                          minimap: vectors.sample.minimap });
  assert.ok(one(LimitFlag.TORSO, 0).includes('TORSO AT LIMIT'));
  assert.ok(one(0, InputFlag.TRACKING_LOST_RIGHT).includes('CONTROLLER TRACKING LOST'));
});

test('the e-stop: latched, released (how to resume), or sent by the page', () => {
  assert.equal(guiModel(vectors.every_flag, open).estop.state, 'LATCHED');
  const released = guiModel(vectors.sample, open).estop;
  assert.equal(released.state, 'RELEASED');
  assert.match(released.text, /both triggers/);
  assert.deepEqual(guiModel(base, open).estop, { state: 'CLEAR', text: null, color: null });
  assert.equal(guiModel(base, open, { localEstop: true }).estop.state, 'SENT');
  assert.equal(guiModel(null, open, { localEstop: true }).estop.state, 'SENT');
});

test('the link line: OK, waiting, old status, warnings, refusals', () => {
  assert.deepEqual(guiModel(base, open).link, { ok: true, text: 'LINK OK' });
  assert.equal(guiModel(null, { state: 'open', warning: null, statusAgeMs: null }).link.text,
               'link open: waiting for the robot');
  assert.equal(guiModel(base, { state: 'open', warning: null, statusAgeMs: 800 }).link.text,
               'status 0.8 s old');
  assert.deepEqual(guiModel(base, { state: 'open', warning: 'the robot rejects our packets: wrong key?',
                                    statusAgeMs: 2000 }).link,
                   { ok: false, text: 'the robot rejects our packets: wrong key?' });
  assert.equal(guiModel(null, { state: 'refused', warning: 'refused by the robot: another operator is connected' }).link.text,
               'refused by the robot: another operator is connected');
  assert.equal(guiModel(null, { state: 'connecting', warning: null }).link.text,
               'connecting to the robot');
});

test('before any status: placeholders, no warnings', () => {
  const m = guiModel(null, open);
  assert.equal(m.arms[0].state, 'NO STATUS');
  assert.equal(m.torso, null);
  assert.equal(m.minimap, null);
  assert.equal(m.countdown, null);
  assert.deepEqual(m.warnings, []);
  assert.equal(m.footer, 'no status yet');
});
