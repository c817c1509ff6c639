// A page with a key the robot does not have: the robot counts every packet as a bad tag and
// accepts none, and the page says so on its link line (from the robot's own report).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SKIP, linkLine, openPage, otherKeyHex, pageState, robotAndBrowser,
         waitState } from './harness.mjs';

const opts = { skip: SKIP };
const rig = robotAndBrowser({ scene: 'base_arm', seconds: 60 });

test('the robot rejects a wrong key and the page says so', opts, async () => {
  const wrong = otherKeyHex(rig.robot.keyHex);
  assert.notEqual(wrong, rig.robot.keyHex);
  const page = await openPage(rig.chrome.browser, rig.robot.url, { keyHex: wrong });
  // The robot's report: {"type":"link","rejected":N,"verdict":"bad_tag"}.
  const s = await waitState(page, (st) => st.link.rejected !== null && st.link.rejected.count > 0);
  assert.equal(s.key, 'loaded');
  assert.equal(s.link.state, 'open');
  assert.equal(s.link.rejected.verdict, 'bad_tag');
  assert.equal(s.status, null);
  await page.waitForFunction(
    () => document.getElementById('link-line').textContent === 'the robot rejects our packets: wrong key?',
    { timeout: 20000, polling: 20 });
  assert.equal(await linkLine(page), 'the robot rejects our packets: wrong key?');
  assert.equal(await page.$eval('#link-line', (e) => e.className), 'bad');
  const gui = await page.evaluate(() => globalThis.teleopPage.gui());
  assert.deepEqual(gui.link, { ok: false, text: 'the robot rejects our packets: wrong key?' });
  const counters = await page.evaluate(() => globalThis.teleopPage.counters());
  assert.ok(counters.sent > 0 && counters.linkReports > 0, JSON.stringify(counters));
  assert.equal(counters.status.accepted, 0);
  assert.equal((await pageState(page)).status, null);
  assert.deepEqual(page.problems, []);
  await page.close();

  const run = await rig.robot.stop();
  assert.equal(run.code, 0, run.stderr);
  assert.ok(run.measures.link.bad_tag > 0, JSON.stringify(run.measures.link));
  assert.equal(run.measures.link.accepted, 0);
  assert.equal(run.measures.link.sessions_started, 0);
  assert.ok(run.measures.page.notices > 0, JSON.stringify(run.measures.page));
  assert.ok(run.log.every((r) => r.left_engaged === 0 && r.right_engaged === 0 && r.base_vx === 0));
});
