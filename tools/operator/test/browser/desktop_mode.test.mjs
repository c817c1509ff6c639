// Desktop mode (no WebXR device; iwer is not installed): the documented key map engages and
// moves the left arm and closes its gripper, a scripted standard-mapping gamepad's left stick
// drives the base, and a second page is refused while this one is live.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { PATIENT_LINK_PARAMS, SKIP, freshInputs, jointChange, linkLine, openPage, pageState,
         robotAndBrowser, screenshotDir, waitState } from './harness.mjs';

const opts = { skip: SKIP };
let page = null;
// Robot ticks of the statuses the page had accepted: before an action (a lower bound of the
// tick it reached the robot) or when its effect was seen (an upper bound of its effect).
const marks = {};

// The page's 960 x 540 panel and its controls, whole.
const rig = robotAndBrowser({ scene: 'base_arm', seconds: 90, params: PATIENT_LINK_PARAMS }, { width: 1100, height: 900 });

const tick = async () => (await pageState(page)).status.tick;
const stick = (axes) => page.evaluate((a) => globalThis.testGamepad.set({ axes: a }), axes);

test('without a headset the page runs in desktop mode', opts, async () => {
  page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex, gamepad: true });
  const s = await waitState(page, (st) => st.status !== null && st.xrModes.length === 0 &&
                                          st.input !== null);
  assert.equal(s.mode, 'desktop');
  assert.equal(s.input.device, 1);
  assert.equal(await page.$eval('#enter-vr', (e) => e.hidden), true);
  assert.equal(await page.$eval('#xr-message', (e) => e.textContent),
               'no headset here: desktop mode (keys below)');
  assert.deepEqual(page.problems, []);
});

test('R engages the left arm, W moves it forward', opts, async () => {
  let s = await pageState(page);
  assert.equal(s.status.arms[0].engaged, false);
  marks.idle = s.status.tick;
  await page.keyboard.down('KeyR');
  s = await waitState(page, (st) => st.status.arms[0].engaged);
  marks.engaged = s.status.tick;
  await page.keyboard.up('KeyR');
  s = await waitState(page, (st) => st.input.hands[0].grip === 0);
  assert.equal(s.status.arms[0].engaged, true);  // the clutch toggles
  const z0 = s.input.hands[0].position[2];
  const e0 = s.status.arms[0].extensionM;
  await page.keyboard.down('KeyW');  // left hand forward (-z) at 0.3 m/s while held
  await waitState(page, (st, z) => st.input.hands[0].position[2] < z - 0.12, z0);
  await page.keyboard.up('KeyW');
  s = await waitState(page, (st, e) => st.status.arms[0].extensionM > e + 0.05, e0);
  marks.moved = s.status.tick;
  assert.equal(s.status.arms[0].engaged, true);
  assert.equal(s.status.arms[1].engaged, false);
});

test('F closes the left gripper while held', opts, async () => {
  marks.trigger = await tick();
  const before = await rig.robot.waitForRows('a log row', (rows) => rows.length > 0);
  const openM = before[before.length - 1].left_gripper;
  await page.keyboard.down('KeyF');
  const s = await waitState(page, (st) => st.status.arms[0].gripperClosed);
  marks.closed = s.status.tick;
  assert.equal(s.input.hands[0].trigger, 1);
  // Held until the fingers have closed past half their opening, however slow the machine.
  await rig.robot.waitForRows('the left gripper closing', (rows) =>
    rows.some((r) => r.tick >= marks.closed && r.left_gripper < 0.5 * openM));
});

test('the gamepad\'s left stick drives the base', opts, async () => {
  marks.drive = await tick();
  const before = await rig.robot.waitForRows('a log row', (rows) => rows.length > 0);
  const x0 = before[before.length - 1].base_x;
  await stick([0, -1, 0, 0]);  // up: the Gamepad API's y points down
  await waitState(page, (st) => st.input.hands[0].pad[1] === 1);
  await rig.robot.waitForRows('the base command', (r) => r.some((x) => x.base_vx > 0.1));
  // Held until the base has gone 5 cm, however slow the machine: the log's check below then
  // does not depend on how long the stick was held.
  await rig.robot.waitForRows('the base moving', (r) => r.some((x) => x.base_x > x0 + 0.06));
  const gui = await page.evaluate(() => globalThis.teleopPage.gui());
  assert.equal(gui.arms[0].state, 'ACTIVE');
  await page.waitForFunction(() => globalThis.teleopPage.gui().link.text === 'LINK OK',
                             { timeout: 20000, polling: 20 });
  // The page down to the key table's summary line.
  const height = await page.$eval('#keys', (e) => Math.ceil(e.getBoundingClientRect().bottom) + 12);
  const width = await page.evaluate(() => document.documentElement.clientWidth);
  await page.screenshot({ path: path.join(screenshotDir(rig.robot.dir), 'operator_desktop.png'),
                          clip: { x: 0, y: 0, width, height } });
  await stick([0, 0, 0, 0]);
  await page.keyboard.up('KeyF');
  await waitState(page, (st) => st.input.hands[0].pad[1] === 0 && st.input.hands[0].trigger === 0);
  marks.released = await tick();
});

test('a second page is refused while the first is live', opts, async () => {
  const second = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex });
  const s = await waitState(second, (st) => st.link.state === 'refused');
  assert.equal(s.link.closeCode, 4001);
  assert.equal(s.link.closeReason, 'another operator is connected');
  await second.waitForFunction(
    () => document.getElementById('link-line').textContent.includes('another operator is connected'),
    { timeout: 20000, polling: 20 });
  assert.equal(await linkLine(second), 'refused by the robot: another operator is connected');
  assert.equal(await second.$eval('#reconnect', (e) => e.hidden), false);
  await second.close();
  // The first page kept the robot.
  await page.bringToFront();
  const t = await tick();
  const after1 = await waitState(page, (st, t0) => st.status.tick > t0 + 100, t);
  assert.equal(after1.link.state, 'open');
  assert.equal(after1.status.inputFlags, 0);
});

test('the robot\'s log shows the arm engaged and moved, the gripper closed, the base driven', opts, async () => {
  await page.close();
  page = null;
  const run = await rig.robot.stop();
  assert.equal(run.code, 0, run.stderr);
  const log = run.log;
  const at = (t) => log.find((r) => r.tick >= t);
  const first = log.find((r) => r.left_engaged === 1);
  assert.ok(first.tick > marks.idle && first.tick <= marks.engaged, `engaged at ${first.tick}`);
  assert.equal(at(marks.moved).left_engaged, 1);
  assert.ok(log.every((r) => r.right_engaged === 0));
  const moveRad = jointChange(at(marks.engaged), at(marks.moved), 'left');
  assert.ok(moveRad > 0.02, `left joints moved ${moveRad} rad`);
  assert.ok(jointChange(at(marks.idle), at(marks.moved), 'right') < 1e-6);
  const open = at(marks.trigger).left_gripper;
  const closing = log.filter((r) => r.tick >= marks.closed && r.tick <= marks.released)
    .map((r) => r.left_gripper);
  assert.ok(Math.min(...closing) < 0.5 * open, `left gripper ${open} m -> ${Math.min(...closing)} m`);
  assert.ok(log.filter((r) => r.tick < marks.drive).every((r) => r.base_vx === 0));
  const driving = log.filter((r) => r.tick >= marks.drive && r.tick <= marks.released);
  assert.ok(Math.max(...driving.map((r) => r.base_x)) > at(marks.drive).base_x + 0.05);
  const fresh = freshInputs(log);
  assert.ok(fresh > 100 && run.measures.link.accepted >= fresh, JSON.stringify(run.measures.link));
  assert.equal(run.measures.link.bad_tag, 0);
  assert.equal(run.measures.page.connections, 2);
  assert.equal(run.measures.page.refused, 1);
});
