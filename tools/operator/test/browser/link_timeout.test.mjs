// The core's link timeout at its default (input_timeout_s = 0.1 s, 50 ticks at 500 Hz):
// the base driven from the page (desktop mode, a scripted gamepad's left stick, packets at
// 90 Hz from a timer), then the page closed: the robot's log shows the base command at zero
// no later than 51 ticks after the last packet it received, on the tick the core reports
// the input lost.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SKIP, assertStopAfterLastPacket, openPage, pageState, robotAndBrowser, timeoutTicks,
         waitState } from './harness.mjs';

const opts = { skip: SKIP };
const rig = robotAndBrowser({ scene: 'base_arm', seconds: 60 });

test('closing the page stops the base within the default link timeout', opts, async () => {
  const page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: rig.robot.keyHex, gamepad: true });
  await waitState(page, (s) => s.status !== null && s.mode === 'desktop');
  await page.evaluate(() => globalThis.testGamepad.set({ axes: [0, -1, 0, 0] }));
  await waitState(page, (s) => s.input.hands[0].pad[1] === 1);
  // Driven now, by the robot's log: then the page goes.
  await rig.robot.waitForRows('the base command', (r) => r.at(-1).base_vx > 0.1);
  const lastSeen = (await pageState(page)).status.tick;
  assert.deepEqual(page.problems, []);
  await page.close();
  await rig.robot.waitForRows('the log past the closed page', (r) => r.at(-1).tick > lastSeen + 250);
  const run = await rig.robot.stop();
  assert.equal(run.code, 0, run.stderr);
  assert.equal(run.measures.params.input_timeout_s, 0.1);  // the core's default
  const limit = timeoutTicks(run.measures);
  assert.equal(limit, 50);
  assertStopAfterLastPacket(run.log, lastSeen, limit);
  assert.equal(run.measures.link.bad_tag, 0);
});
