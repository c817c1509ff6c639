// Device detection and the gamepad mapping per controller, with the real input-profile
// registry from node_modules (the files the page fetches from /vendor/registry/): the Quest 3
// Touch Plus and Quest Touch (device 1), the Vive wand (device 0, the centre click as its
// menu), and any other xr-standard controller (the Quest-style fallback).

import { describe, test } from 'node:test';
import assert from 'node:assert/strict';

import { loadRegistryJson } from './helpers.mjs';
import { DeviceKind, ProfileRegistry, VIVE_MENU_RADIUS, XR_STANDARD_LAYOUT, detectDevice,
         mappingFromLayout, readHand } from '../www/devices.js';

const registry = new ProfileRegistry(loadRegistryJson);

/** A Gamepad-like object: `pressed` {index: value}, `axes` the axes array. */
function gamepad(n, pressed = {}, axes = [0, 0, 0, 0]) {
  const buttons = Array.from({ length: n }, (_, i) => ({
    pressed: i in pressed && pressed[i] > 0.5, touched: i in pressed, value: pressed[i] ?? 0,
  }));
  return { mapping: 'xr-standard', buttons, axes };
}

// What the Quest Browser reports for a Quest 3's controllers.
const QUEST3 = ['meta-quest-touch-plus', 'oculus-touch-v3', 'oculus-touch',
                'generic-trigger-squeeze-thumbstick'];
const VIVE = ['htc-vive', 'generic-trigger-squeeze-touchpad'];

describe('detectDevice', () => {
  test('Quest 3 Touch Plus and Quest Touch v3 are device 1 (kQuest3)', () => {
    assert.deepEqual(detectDevice(QUEST3),
                     { kind: DeviceKind.QUEST, device: 1, profileId: 'meta-quest-touch-plus' });
    assert.deepEqual(detectDevice(['oculus-touch-v3', 'oculus-touch']),
                     { kind: DeviceKind.QUEST, device: 1, profileId: 'oculus-touch-v3' });
  });

  test('the Vive wand is device 0 (kViveWand)', () => {
    assert.deepEqual(detectDevice(VIVE), { kind: DeviceKind.VIVE, device: 0, profileId: 'htc-vive' });
  });

  test('anything else falls back to device 1', () => {
    for (const ids of [['valve-index', 'generic-trigger-squeeze-touchpad-thumbstick'],
                       ['htc-vive-cosmos'], ['generic-trigger-squeeze-thumbstick'], [], undefined]) {
      const d = detectDevice(ids);
      assert.equal(d.kind, DeviceKind.GENERIC);
      assert.equal(d.device, 1);
    }
  });
});

describe('Quest 3 Touch Plus (registry layout)', async () => {
  const left = await registry.mappingFor(QUEST3, 'left');
  const right = await registry.mappingFor(QUEST3, 'right');

  test('indices come from the registry', () => {
    assert.equal(left.registryProfileId, 'meta-quest-touch-plus');
    assert.deepEqual({ ...left, registryProfileId: undefined }, {
      kind: DeviceKind.QUEST, device: 1, trigger: 0, squeeze: 1, padButton: 3, padX: 2, padY: 3,
      menuButtons: [7, 5], viveCentreMenu: false, registryProfileId: undefined,
    });
    assert.deepEqual(right.menuButtons, [5], 'right: B');
  });

  test('analog grip and trigger, stick y up, stick click as the pad click', () => {
    const h = readHand(gamepad(7, { 0: 0.3, 1: 0.8, 3: 1 }, [0, 0, 0.5, -0.75]), right);
    assert.deepEqual(h, { grip: 0.8, trigger: 0.3, pad: [0.5, 0.75], menu: false, padPressed: true });
  });

  test('menu: Y or the menu button on the left, B on the right; A and X are not', () => {
    assert.equal(readHand(gamepad(8, { 5: 1 }), left).menu, true, 'Y');
    assert.equal(readHand(gamepad(8, { 7: 1 }), left).menu, true, 'menu');
    assert.equal(readHand(gamepad(8, { 4: 1 }), left).menu, false, 'X');
    assert.equal(readHand(gamepad(7, { 5: 1 }), right).menu, true, 'B');
    assert.equal(readHand(gamepad(7, { 4: 1 }), right).menu, false, 'A');
  });

  test('oculus-touch-v3 alone maps the same way', async () => {
    const m = await registry.mappingFor(['oculus-touch-v3'], 'right');
    assert.equal(m.registryProfileId, 'oculus-touch-v3');
    assert.deepEqual([m.device, m.padButton, m.padX, m.padY, m.menuButtons], [1, 3, 2, 3, [5]]);
  });
});

describe('Vive wand (registry layout)', async () => {
  const m = await registry.mappingFor(VIVE, 'right');

  test('indices come from the registry; its menu is reserved, so none is readable', () => {
    assert.equal(m.registryProfileId, 'htc-vive');
    assert.deepEqual([m.kind, m.device, m.trigger, m.squeeze, m.padButton, m.padX, m.padY],
                     [DeviceKind.VIVE, 0, 0, 1, 2, 0, 1]);
    assert.deepEqual(m.menuButtons, []);
    assert.equal(m.viveCentreMenu, true);
  });

  test('grip and trigger are binary: their click, as 0 or 1', () => {
    assert.deepEqual(readHand(gamepad(4, { 0: 0.4, 1: 1 }), m).grip, 1);
    assert.deepEqual(readHand(gamepad(4, { 0: 0.4, 1: 1 }), m).trigger, 0, 'not clicked');
    assert.deepEqual(readHand(gamepad(4, { 0: 0.9 }), m).trigger, 1);
  });

  test('a click off centre is the pad click; in the centre it is the menu', () => {
    const off = readHand(gamepad(4, { 2: 1 }, [0, -0.8]), m);
    assert.deepEqual(off, { grip: 0, trigger: 0, pad: [0, 0.8], menu: false, padPressed: true });
    const centre = readHand(gamepad(4, { 2: 1 }, [0.1, 0.1]), m);
    assert.deepEqual([centre.menu, centre.padPressed], [true, false]);
    const edge = readHand(gamepad(4, { 2: 1 }, [VIVE_MENU_RADIUS, 0]), m);
    assert.deepEqual([edge.menu, edge.padPressed], [false, true], 'the radius is outside');
    const touch = readHand(gamepad(4, {}, [0.1, 0.1]), m);
    assert.deepEqual([touch.menu, touch.padPressed], [false, false], 'a touch is no click');
  });
});

describe('generic xr-standard fallback', async () => {
  test('an unknown controller with only generic ids gets the thumbstick and no menu', async () => {
    const m = await registry.mappingFor(['acme-wand', 'generic-trigger-squeeze-thumbstick'], 'left');
    assert.equal(m.registryProfileId, 'generic-trigger-squeeze-thumbstick');
    assert.deepEqual([m.kind, m.device, m.trigger, m.squeeze, m.padButton, m.padX, m.padY,
                      m.menuButtons], [DeviceKind.GENERIC, 1, 0, 1, 3, 2, 3, []]);
    const h = readHand(gamepad(4, { 0: 0.7, 1: 0.2, 3: 1 }, [0, 0, -1, 1]), m);
    assert.deepEqual(h, { grip: 0.2, trigger: 0.7, pad: [-1, -1], menu: false, padPressed: true });
  });

  test('a touchpad-only controller reads its touchpad', async () => {
    const m = await registry.mappingFor(['generic-trigger-squeeze-touchpad'], 'right');
    assert.deepEqual([m.device, m.padButton, m.padX, m.padY], [1, 2, 0, 1]);
    assert.deepEqual(readHand(gamepad(3, { 2: 1 }, [0.5, 0.5]), m).pad, [0.5, -0.5]);
  });

  test('the Valve Index (in the registry, not a Vive wand) maps Quest-style; HP Reverb has B', async () => {
    const index = await registry.mappingFor(['valve-index'], 'right');
    assert.deepEqual([index.kind, index.device, index.padButton, index.padX, index.padY],
                     [DeviceKind.GENERIC, 1, 3, 2, 3]);
    const hp = await registry.mappingFor(['hp-mixed-reality'], 'right');
    assert.deepEqual(hp.menuButtons, [5]);
  });

  test('ids the registry does not know: the fixed xr-standard indices', async () => {
    const m = await registry.mappingFor(['acme-wand'], 'right');
    assert.equal(m.registryProfileId, null);
    assert.deepEqual(m, { ...mappingFromLayout(DeviceKind.GENERIC, XR_STANDARD_LAYOUT),
                          registryProfileId: null });
    assert.deepEqual([m.trigger, m.squeeze, m.padButton, m.padX, m.padY], [0, 1, 3, 2, 3]);
  });

  test('an unreadable registry still maps (xr-standard indices), Vive stays device 0', async () => {
    const broken = new ProfileRegistry(async () => { throw new Error('404'); });
    const m = await broken.mappingFor(VIVE, 'left');
    assert.deepEqual([m.device, m.viveCentreMenu, m.padButton, m.padX, m.padY, m.registryProfileId],
                     [0, true, 2, 0, 1, null]);
  });

  test('no gamepad: everything released', () => {
    const m = mappingFromLayout(DeviceKind.GENERIC, null);
    assert.deepEqual(readHand(null, m),
                     { grip: 0, trigger: 0, pad: [0, 0], menu: false, padPressed: false });
  });
});
