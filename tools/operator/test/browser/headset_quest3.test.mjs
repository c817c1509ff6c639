// An emulated Meta Quest 3 (iwer) drives the real robot program: the page offers and starts
// an immersive-vr session; the right grip engages the right arm and the controller's motion
// moves it; the right trigger closes its gripper; the left thumbstick drives the base;
// closing the page stops the base within the core's link timeout. The robot's own tick log
// (log.csv) is the evidence of what the robot did; the statuses the page accepted give the
// robot ticks at which each step was seen.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PATIENT_LINK_PARAMS, SKIP, assertStopAfterLastPacket, enterVr, freshInputs, jointChange,
         openPage, pageState, robotAndBrowser, timeoutTicks, waitState } from './harness.mjs';

const opts = { skip: SKIP };
let page = null;
// Robot ticks of the statuses the page had accepted: before an action (a lower bound of the
// tick it reached the robot) or when its effect was seen (an upper bound of its effect).
const marks = {};
let run = null;    // what teleop_onboard left when stopped

// base_arm: the base and both arms free, the room clear ahead of the robot.
const rig = robotAndBrowser({ scene: 'base_arm', seconds: 90, params: PATIENT_LINK_PARAMS });

/** Runs fn in the page with iwer's controller of `hand`. */
const controller = (hand, fn, arg = null) => page.evaluate(
  `(${fn.toString()})(globalThis.testHeadset.device.controllers[${JSON.stringify(hand)}], ${JSON.stringify(arg)})`);

test('the page offers immersive-vr on a Quest 3 and starts it from Enter VR', opts, async () => {
  page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex, headset: 'metaQuest3' });
  const offered = await waitState(page, (s) => s.xrModes.length > 0);
  assert.ok(offered.xrModes.includes('immersive-vr'));
  assert.equal(offered.mode, 'desktop');
  const s = await enterVr(page);
  assert.equal(s.mode, 'immersive-vr');
  assert.deepEqual(s.controllers.map((c) => [c.handedness, c.kind, c.device, c.profiles[0]]),
                   [['left', 'quest', 1, 'meta-quest-touch-plus'],
                    ['right', 'quest', 1, 'meta-quest-touch-plus']]);
  assert.equal(s.input.device, 1);
  assert.equal(s.input.head.tracked, true);
  assert.ok(s.input.hands.every((h) => h.tracked));
  // One view, one renderer, even when Enter VR is pressed as soon as it shows.
  assert.equal(await page.evaluate(() => globalThis.testHeadset.webglContexts()), 1);
  assert.deepEqual(page.problems, []);
});

test('the right grip engages the right arm and the controller moves it', opts, async () => {
  let s = await pageState(page);
  assert.equal(s.status.arms[1].engaged, false);
  marks.idle = s.status.tick;
  await controller('right', (c) => c.updateButtonValue('squeeze', 1));
  s = await waitState(page, (st) => st.status.arms[1].engaged);
  marks.engaged = s.status.tick;
  const ext0 = s.status.arms[1].extensionM;
  // The clutch is a toggle (the default): releasing the grip keeps the arm engaged.
  await controller('right', (c) => c.updateButtonValue('squeeze', 0));
  s = await waitState(page, (st) => st.input.hands[1].grip === 0);
  assert.equal(s.status.arms[1].engaged, true);
  // 12 cm forward and 5 cm down at 0.2 m/s, a step each frame (the grip pose the page reads
  // is iwer's controller position and a fixed offset: compare the change).
  const z0 = s.input.hands[1].position[2];
  await page.evaluate(() => {
    const p = globalThis.testHeadset.device.controllers.right.position;
    return globalThis.testHeadset.glide('right', [p.x, p.y - 0.05, p.z - 0.12], 0.2);
  });
  await waitState(page, (st, z) => Math.abs(st.input.hands[1].position[2] - z) < 1e-3, z0 - 0.12);
  s = await waitState(page, (st, e0) => st.status.arms[1].extensionM > e0 + 0.05, ext0);
  marks.moved = s.status.tick;
  assert.equal(s.status.arms[1].engaged, true);
  assert.equal(s.status.arms[0].engaged, false);
});

test('the right trigger closes the right gripper', opts, async () => {
  marks.trigger = (await pageState(page)).status.tick;
  const before = await rig.robot.waitForRows('a log row', (rows) => rows.length > 0);
  const openM = before[before.length - 1].right_gripper;
  await controller('right', (c) => c.updateButtonValue('trigger', 1));
  const s = await waitState(page, (st) => st.status.arms[1].gripperClosed);
  marks.gripper = s.status.tick;
  assert.equal(s.input.hands[1].trigger, 1);
  assert.equal(s.status.arms[1].engaged, true);
  // The fingers close past half their opening before the test goes on, however slow the
  // machine: the log's check below then does not depend on how long the run lasts.
  await rig.robot.waitForRows('the right gripper closing', (rows) =>
    rows.some((r) => r.tick >= marks.gripper && r.right_gripper < 0.5 * openM));
});

test('the left thumbstick drives the base', opts, async () => {
  marks.drive = (await pageState(page)).status.tick;
  await controller('left', (c) => c.updateAxes('thumbstick', 0, -1));  // the Gamepad API's y is down
  await waitState(page, (st) => st.input.hands[0].pad[1] === 1);
  // The robot's command ramps up to its cap: wait for it in the robot's own log.
  const rows = await rig.robot.waitForRows('the base command', (r) => r.some((x) => x.base_vx > 0.1));
  assert.ok(rows.at(-1).base_x > 0);
  // Held until the base has gone 5 cm, however slow the machine (the log's check below).
  await rig.robot.waitForRows('the base moving', (r) =>
    r.some((x) => x.tick >= marks.drive && x.base_x > rows.at(-1).base_x + 0.06));
});

test('closing the page stops the base within the link timeout', opts, async () => {
  const s = await pageState(page);
  const lastSeen = s.status.tick;
  await page.close();
  page = null;
  // Robot time, not wall time: wait until the log is well past the timeout.
  const limit = 500;  // PATIENT_LINK_PARAMS: 1 s at 500 Hz (checked below)
  await rig.robot.waitForRows('the log past the closed page', (r) => r.at(-1).tick > lastSeen + 2 * limit);
  run = await rig.robot.stop();
  assert.equal(run.code, 0, run.stderr);
  assert.equal(timeoutTicks(run.measures), limit);
  assertStopAfterLastPacket(run.log, lastSeen, limit);
});

test('the robot\'s log shows the arm engaged and moved, the gripper closed, the base driven', opts, () => {
  assert.ok(run !== null, 'the robot was stopped by the previous test');
  const log = run.log;
  const at = (tick) => log.find((r) => r.tick >= tick);
  const idle = at(marks.idle);
  const engaged = at(marks.engaged);
  const moved = at(marks.moved);
  // The statuses' ticks are the log's: the arm engaged after the grip, by the status seen.
  const first = log.find((r) => r.right_engaged === 1);
  assert.ok(first.tick > marks.idle && first.tick <= marks.engaged, `engaged at ${first.tick}`);
  assert.equal(idle.right_engaged, 0);
  assert.equal(engaged.right_engaged, 1);
  assert.equal(moved.right_engaged, 1);
  assert.ok(log.every((r) => r.left_engaged === 0));
  // The right arm followed the controller; the left one, never engaged, stayed put.
  const moveRad = jointChange(engaged, moved, 'right');
  assert.ok(moveRad > 0.02, `right joints moved ${moveRad} rad`);
  assert.ok(jointChange(idle, moved, 'left') < 1e-6);
  // The gripper: open until the trigger, closing after it.
  const open = at(marks.trigger).right_gripper;
  const closing = log.filter((r) => r.tick >= marks.gripper).map((r) => r.right_gripper);
  assert.ok(log.filter((r) => r.tick <= marks.trigger).every((r) => r.right_gripper === open));
  assert.ok(Math.min(...closing) < 0.5 * open, `right gripper ${open} m -> ${Math.min(...closing)} m`);
  // The base: still before the thumbstick, then commanded forward, and it moved forward.
  assert.ok(log.filter((r) => r.tick < marks.drive).every((r) => r.base_vx === 0));
  const driving = log.filter((r) => r.tick >= marks.drive);
  assert.ok(Math.max(...driving.map((r) => r.base_vx)) > 0.1);
  assert.ok(Math.max(...driving.map((r) => r.base_x)) > at(marks.drive).base_x + 0.05);
  // Every packet the page sent was authentic, on one connection.
  const fresh = freshInputs(log);
  assert.ok(fresh > 10 && run.measures.link.accepted >= fresh, JSON.stringify(run.measures.link));
  assert.equal(run.measures.link.bad_tag, 0);
  assert.equal(run.measures.page.connections, 1);
});
