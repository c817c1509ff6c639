// The panel in the headset: an emulated Quest 3 (iwer) with the right arm engaged and its
// gripper closed; the layer three.js renders (the panel that follows the view) is captured
// and saved as operator_headset.png (docs/operator_headset.png is one such capture), and
// its pixels show the arm's state, the torso gauge and the mini-map.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { PATIENT_LINK_PARAMS, SKIP, enterVr, grabXrLayer, openPage, pageState, robotAndBrowser,
         screenshotDir, waitState } from './harness.mjs';

const opts = { skip: SKIP };
  // A larger layer and a 60 degree field of view (iwer's default is 90) put the panel's
  // 960 x 540 pixels on about as many of the layer's.
const rig = robotAndBrowser({ scene: 'base_arm', seconds: 60, params: PATIENT_LINK_PARAMS }, { width: 1280, height: 800 });

test('the headset panel shows the arm, the torso gauge and the mini-map', opts, async () => {
  const page = await openPage(rig.chrome.browser, rig.robot.url, {
    keyHex: rig.robot.keyHex, headset: 'metaQuest3', headsetOptions: { fovy: Math.PI / 3 } });
  await enterVr(page);
  const press = (button, v) => page.evaluate(
    `globalThis.testHeadset.device.controllers.right.updateButtonValue(${JSON.stringify(button)}, ${v})`);
  await press('squeeze', 1);
  await waitState(page, (s) => s.status.arms[1].engaged);
  await press('squeeze', 0);
  await press('trigger', 1);
  await waitState(page, (s) => s.status.arms[1].gripperClosed && s.input.hands[1].grip === 0);
  const gui = await page.evaluate(() => globalThis.teleopPage.gui());
  assert.equal(gui.mode, 'immersive-vr');
  assert.equal(gui.arms[0].state, 'PAUSED');
  assert.match(gui.arms[1].line, /^gripper closed {3}reach \d\.\d\d m$/);
  assert.equal(gui.torso.text, '0.10 m');  // the scene's lift
  assert.ok(gui.minimap.points.length > 10);
  assert.deepEqual(gui.warnings, []);

  const file = path.join(screenshotDir(rig.robot.dir), 'operator_headset.png');
  // The status must be fresh at the capture: the page's main thread is slow here (software
  // WebGL), and it refuses statuses it reads 100 ms late as the robot's OperatorSender would.
  const shot = await grabXrLayer(page, file, {
    when: (g) => g.arms[1].state === 'ACTIVE' && g.arms[1].line.startsWith('gripper closed') &&
                 g.link.text === 'LINK OK',
    colors: { active: '#26b34d', paused: '#737373', torso: '#4099f2', clear: '#4de666' } });
  // The panel (16:9) fills a good part of the layer, and inside it: the ACTIVE badge, the
  // PAUSED one, the torso gauge's bar, the mini-map's clear returns and LINK OK.
  assert.ok(shot.width > 600 && shot.width < shot.layer[0], JSON.stringify(shot));
  assert.ok(Math.abs(shot.width / shot.height - 16 / 9) < 0.15, JSON.stringify(shot));
  for (const [name, n] of Object.entries(shot.counts)) {
    assert.ok(n > 200, `${name}: ${n} pixels (${JSON.stringify(shot)})`);
  }
  const s = await pageState(page);
  assert.equal(s.status.arms[1].engaged, true);
  assert.deepEqual(page.problems, []);
});
