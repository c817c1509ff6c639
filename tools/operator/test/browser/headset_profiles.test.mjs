// Other headsets than the Quest 3 reach engagement through their own input profiles: a Meta
// Quest Pro (Touch Pro controllers, "meta-quest-touch-pro": not a Quest 3 or Vive id, so the
// fallback row, device 1, with the registry's layout for its buttons) and a Quest 2 (Touch
// v3, "oculus-touch-v3": the Quest row). One robot, one page after the other.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PATIENT_LINK_PARAMS, SKIP, enterVr, openPage, pageState, robotAndBrowser,
         waitState } from './harness.mjs';

const opts = { skip: SKIP };
const marks = {};

const rig = robotAndBrowser({ scene: 'base_arm', seconds: 60, params: PATIENT_LINK_PARAMS });

const button = (page, hand, id, v) => page.evaluate(
  `globalThis.testHeadset.device.controllers[${JSON.stringify(hand)}].updateButtonValue(${JSON.stringify(id)}, ${v})`);

test('a Quest Pro maps to the fallback row and engages the right arm', opts, async () => {
  const page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex, headset: 'metaQuestPro' });
  let s = await enterVr(page);
  assert.deepEqual(s.controllers.map((c) => [c.handedness, c.kind, c.device, c.profiles[0]]),
                   [['left', 'generic', 1, 'meta-quest-touch-pro'],
                    ['right', 'generic', 1, 'meta-quest-touch-pro']]);
  assert.equal(s.input.device, 1);
  marks.proIdle = s.status.tick;
  await button(page, 'right', 'squeeze', 1);
  s = await waitState(page, (st) => st.status.arms[1].engaged);
  marks.proEngaged = s.status.tick;
  assert.equal(s.input.hands[1].grip, 1);
  await button(page, 'right', 'squeeze', 0);
  marks.proTrigger = (await pageState(page)).status.tick;
  const before = await rig.robot.waitForRows('a log row', (rows) => rows.length > 0);
  const openM = before[before.length - 1].right_gripper;
  await button(page, 'right', 'trigger', 1);
  s = await waitState(page, (st) => st.status.arms[1].gripperClosed);
  marks.proClosed = s.status.tick;
  assert.equal(s.status.arms[1].engaged, true);
  // The fingers close past half their opening before this page goes, however slow the
  // machine: the log's check below then does not depend on it.
  await rig.robot.waitForRows('the right gripper closing', (rows) =>
    rows.some((r) => r.tick >= marks.proClosed && r.right_gripper < 0.5 * openM));
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('a Quest 2 maps to the Quest row and engages the left arm', opts, async () => {
  const page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex, headset: 'metaQuest2' });
  let s = await enterVr(page);
  assert.deepEqual(s.controllers.map((c) => [c.handedness, c.kind, c.device, c.profiles[0]]),
                   [['left', 'quest', 1, 'oculus-touch-v3'], ['right', 'quest', 1, 'oculus-touch-v3']]);
  marks.q2Idle = s.status.tick;
  await button(page, 'left', 'squeeze', 1);
  s = await waitState(page, (st) => st.status.arms[0].engaged);
  marks.q2Engaged = s.status.tick;
  assert.deepEqual(page.problems, []);
  await page.close();
});

test('the robot\'s log shows both engagements', opts, async () => {
  const run = await rig.robot.stop();
  assert.equal(run.code, 0, run.stderr);
  const log = run.log;
  const at = (tick) => log.find((r) => r.tick >= tick);
  const firstRight = log.find((r) => r.right_engaged === 1);
  assert.ok(firstRight.tick > marks.proIdle && firstRight.tick <= marks.proEngaged);
  const open = at(marks.proTrigger).right_gripper;
  const closing = log.filter((r) => r.tick >= marks.proClosed).map((r) => r.right_gripper);
  assert.ok(Math.min(...closing) < 0.5 * open, `right gripper ${open} m -> ${Math.min(...closing)} m`);
  assert.ok(log.filter((r) => r.tick <= marks.q2Idle).every((r) => r.left_engaged === 0));
  const firstLeft = log.find((r) => r.left_engaged === 1);
  assert.ok(firstLeft.tick > marks.q2Idle && firstLeft.tick <= marks.q2Engaged);
  assert.equal(run.measures.link.bad_tag, 0);
  assert.equal(run.measures.link.sessions_started, 2);
  assert.equal(run.measures.page.connections, 2);
  assert.equal(run.measures.page.refused, 0);
});
