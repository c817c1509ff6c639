// WebXR poses to packet poses (frames.js), and the headset reading of one XR frame
// (xr_input.js) with stand-ins for XRFrame, XRInputSource and Gamepad.

import { test } from 'node:test';
import assert from 'node:assert/strict';

import { loadRegistryJson } from './helpers.mjs';
import { poseFromTransform, trackedPoseFromXRPose } from '../www/frames.js';
import { XrInput, offeredModes } from '../www/xr_input.js';
import { ProfileRegistry } from '../www/devices.js';

const transform = (p, q) => ({ position: { x: p[0], y: p[1], z: p[2], w: 1 },
                               orientation: { x: q[0], y: q[1], z: q[2], w: q[3] } });

test('XRRigidTransform (x, y, z, w) becomes the packet pose (w, x, y, z), axes unchanged', () => {
  const t = transform([0.1, 1.5, -0.3], [0.1, 0.2, 0.3, 0.9273618]);
  assert.deepEqual(poseFromTransform(t),
                   { position: [0.1, 1.5, -0.3], orientation: [0.9273618, 0.1, 0.2, 0.3] });
});

test('a yaw to the left in WebXR (about +y) is the same quaternion in the packet', () => {
  const s = Math.sin(Math.PI / 4);
  const c = Math.cos(Math.PI / 4);
  assert.deepEqual(poseFromTransform(transform([0, 0, 0], [0, s, 0, c])).orientation, [c, 0, s, 0]);
});

test('no pose is untracked; a pose is tracked (valid), its position emulated or not', () => {
  assert.deepEqual(trackedPoseFromXRPose(null),
                   { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0] });
  const t = transform([1, 2, 3], [0, 0, 0, 1]);
  assert.deepEqual(trackedPoseFromXRPose({ transform: t, emulatedPosition: false }),
                   { tracked: true, position: [1, 2, 3], orientation: [1, 0, 0, 0] });
  assert.equal(trackedPoseFromXRPose({ transform: t, emulatedPosition: true }).tracked, true);
});

function button(v) {
  return { pressed: v > 0.5, touched: v > 0, value: v };
}

function fakeSession(sources) {
  const listeners = [];
  return {
    inputSources: sources,
    addEventListener: (name, fn) => listeners.push([name, fn]),
    fire: (added, removed) => listeners.forEach(([n, fn]) => n === 'inputsourceschange' &&
                                                          fn({ added, removed })),
  };
}

test('one XR frame: viewer pose as head, each hand by handedness, device from the right', async () => {
  const left = { handedness: 'left', profiles: ['meta-quest-touch-plus'], gripSpace: 'gl',
                 gamepad: { buttons: [0, 0.9, 0, 0, 0, 1, 0, 0].map(button), axes: [0, 0, 0.2, 0.4] } };
  const right = { handedness: 'right', profiles: ['htc-vive'], gripSpace: 'gr',
                  gamepad: { buttons: [1, 0, 1, 0].map(button), axes: [0.05, 0.05] } };
  const screen = { handedness: 'none', profiles: [], gripSpace: null, gamepad: null };
  const session = fakeSession([left, right, screen]);
  const xr = new XrInput(new ProfileRegistry(loadRegistryJson));
  xr.attach(session);
  await xr.whenMapped();
  const frame = {
    session,
    getViewerPose: () => ({ transform: transform([0, 1.6, 0], [0, 0, 0, 1]), emulatedPosition: false }),
    getPose: (space) => (space === 'gl'
      ? { transform: transform([-0.2, 1, -0.4], [0, 0, 0, 1]), emulatedPosition: false }
      : null),
  };
  const { input, controllers } = xr.read(frame, 'ref', true);
  assert.equal(input.estop, true);
  assert.equal(input.device, 0, 'the right controller (a Vive wand) decides');
  assert.deepEqual(input.head, { tracked: true, position: [0, 1.6, 0], orientation: [1, 0, 0, 0] });
  assert.deepEqual(input.hands[0], { tracked: true, position: [-0.2, 1, -0.4],
                                     orientation: [1, 0, 0, 0], grip: 0.9, trigger: 0,
                                     pad: [0.2, -0.4], menu: true, padPressed: false });
  assert.equal(input.hands[1].tracked, false, 'no pose this frame');
  assert.deepEqual([input.hands[1].trigger, input.hands[1].menu, input.hands[1].padPressed],
                   [1, true, false], 'Vive: a centre click is the menu');
  assert.deepEqual(controllers.map((c) => [c.handedness, c.kind, c.device]),
                   [['left', 'quest', 1], ['right', 'vive', 0]]);

  session.inputSources = [left];
  session.fire([], [right]);
  const after = xr.read(frame, 'ref');
  assert.equal(after.input.device, 1, 'only the Quest controller left');
  assert.equal(after.input.hands[1].tracked, false);
});

test('offeredModes asks for both modes; none without WebXR', async () => {
  assert.deepEqual(await offeredModes(undefined), []);
  const xr = { isSessionSupported: async (m) => m === 'immersive-vr' };
  assert.deepEqual(await offeredModes(xr), ['immersive-vr']);
  const failing = { isSessionSupported: async () => { throw new Error('SecurityError'); } };
  assert.deepEqual(await offeredModes(failing), []);
});
