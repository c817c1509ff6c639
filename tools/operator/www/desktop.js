// Desktop mode (no headset): the keyboard and a Gamepad API controller drive the same raw
// input a headset gives (device 1, the Quest mapping: analog values and sticks), sent at a
// fixed rate near 90 Hz. Keys are physical positions (KeyboardEvent.code; the labels below
// are a US QWERTY's), held keys act for as long as they are held. Poses move in the stage
// frame (x right, y up, -z forward) at MOVE_MPS and turn about its axes at TURN_RADPS.
//
//   what                    left hand            right hand
//   move right / left       D / A                L / J
//   move back / forward     S / W                K / I
//   move up / down          E / Q                O / U
//   with Shift held: pitch up / down (S / W, K / I), yaw left / right (A / D, J / L),
//                    roll left / right (Q / E, U / O)
//   grip (held)             R                    Y
//   trigger (held)          F                    H
//   menu (held)             C                    M
//   pad / thumbstick        arrow keys           Home up, End down, Delete left, Page Down
//                                                right (or numpad 8 / 2 / 4 / 6)
//   stick click             V                    N
//   tracked on / off        1                    2
//   head: Z / X turn left / right, Shift+Z / Shift+X look up / down; 3 tracked on / off
//   0: every pose back to its start
//   Space: e-stop (the page keeps sending the e-stop flag); Enter: release it (the robot
//   then stays stopped until both triggers are held for 1 s)
//
// Gamepad (the browser's "standard" mapping, e.g. an Xbox controller): left stick = left
// pad, right stick = right pad, LT / RT = triggers (analog), LB / RB = grips, View (Back) /
// Menu (Start) = left / right menu, stick clicks = pad clicks (both held: the e-stop
// gesture). The poses come from the keyboard only.

export const SEND_HZ = 90;
export const MOVE_MPS = 0.3;
export const TURN_RADPS = Math.PI / 3;

export const START_POSES = Object.freeze({
  head: { position: [0, 1.6, 0], orientation: [1, 0, 0, 0] },
  left: { position: [-0.25, 1.0, -0.5], orientation: [1, 0, 0, 0] },
  right: { position: [0.25, 1.0, -0.5], orientation: [1, 0, 0, 0] },
});

/** The key map (KeyboardEvent.code values). */
export const KEYMAP = Object.freeze({
  hands: [
    { xPlus: 'KeyD', xMinus: 'KeyA', zPlus: 'KeyS', zMinus: 'KeyW', yPlus: 'KeyE', yMinus: 'KeyQ',
      grip: 'KeyR', trigger: 'KeyF', menu: 'KeyC', padClick: 'KeyV', tracked: 'Digit1',
      padUp: ['ArrowUp'], padDown: ['ArrowDown'], padLeft: ['ArrowLeft'],
      padRight: ['ArrowRight'] },
    { xPlus: 'KeyL', xMinus: 'KeyJ', zPlus: 'KeyK', zMinus: 'KeyI', yPlus: 'KeyO', yMinus: 'KeyU',
      grip: 'KeyY', trigger: 'KeyH', menu: 'KeyM', padClick: 'KeyN', tracked: 'Digit2',
      padUp: ['Home', 'Numpad8'], padDown: ['End', 'Numpad2'], padLeft: ['Delete', 'Numpad4'],
      padRight: ['PageDown', 'Numpad6'] },
  ],
  head: { yawLeft: 'KeyZ', yawRight: 'KeyX', tracked: 'Digit3' },
  reset: 'Digit0',
  estop: 'Space',
  release: 'Enter',
});

/** Standard-mapping gamepad indices. */
export const GAMEPAD = Object.freeze({
  leftTrigger: 6, rightTrigger: 7, leftGrip: 4, rightGrip: 5, leftMenu: 8, rightMenu: 9,
  leftStickClick: 10, rightStickClick: 11, leftStick: [0, 1], rightStick: [2, 3],
});

/** q = a (x) b, both (w, x, y, z). */
export function quatMultiply(a, b) {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [aw * bw - ax * bx - ay * by - az * bz,
          aw * bx + ax * bw + ay * bz - az * by,
          aw * by - ax * bz + ay * bw + az * bx,
          aw * bz + ax * by - ay * bx + az * bw];
}

/** Rotates q by `angle` [rad] about a stage axis (0 x, 1 y, 2 z), renormalised. */
export function rotateAboutStageAxis(q, axis, angle) {
  const d = [Math.cos(angle / 2), 0, 0, 0];
  d[1 + axis] = Math.sin(angle / 2);
  const r = quatMultiply(d, q);
  const n = Math.hypot(...r);
  return r.map((v) => v / n);
}

function copyPose(p) {
  return { position: [...p.position], orientation: [...p.orientation] };
}

/** The keyboard and gamepad rig's state: poses, tracked bits, the page's e-stop. */
export class DesktopRig {
  constructor() {
    this.keys = new Set();
    this.estop = false;
    this.reset();
  }

  /** Every pose to its start, everything tracked. */
  reset() {
    this.head = { tracked: true, ...copyPose(START_POSES.head) };
    this.hands = [{ tracked: true, ...copyPose(START_POSES.left) },
                  { tracked: true, ...copyPose(START_POSES.right) }];
  }

  /** A key went down (KeyboardEvent.code). Returns true when the key is one of the map's. */
  keyDown(code) {
    const first = !this.keys.has(code);
    this.keys.add(code);
    if (first) {
      if (code === KEYMAP.estop) this.estop = true;
      if (code === KEYMAP.release) this.estop = false;
      if (code === KEYMAP.reset) this.reset();
      if (code === KEYMAP.head.tracked) this.head.tracked = !this.head.tracked;
      KEYMAP.hands.forEach((k, i) => {
        if (code === k.tracked) this.hands[i].tracked = !this.hands[i].tracked;
      });
    }
    return isMapped(code);
  }

  keyUp(code) {
    this.keys.delete(code);
  }

  /** Releases every key (the window lost focus: no key may stay held). */
  releaseAll() {
    this.keys.clear();
  }

  /** Sets or clears the page's e-stop (the on-screen buttons). */
  setEstop(on) {
    this.estop = on === true;
  }

  /**
   * Advances the poses by dtS [s] of held keys and returns the raw input of this sample
   * (sanitize.js takes it from there). gamepad: a standard-mapping Gamepad or null.
   */
  step(dtS, gamepad = null) {
    const dt = Number.isFinite(dtS) && dtS > 0 ? Math.min(dtS, 0.1) : 0;
    const shift = this.keys.has('ShiftLeft') || this.keys.has('ShiftRight');
    const held = (c) => this.keys.has(c);
    const axisKeys = (plus, minus) => (held(plus) ? 1 : 0) - (held(minus) ? 1 : 0);
    KEYMAP.hands.forEach((k, i) => {
      const p = this.hands[i];
      const x = axisKeys(k.xPlus, k.xMinus);
      const y = axisKeys(k.yPlus, k.yMinus);
      const z = axisKeys(k.zPlus, k.zMinus);
      if (shift) {
        // S / K pitch up (+x), A / J yaw left (+y), Q / U roll left (+z).
        p.orientation = rotateAboutStageAxis(p.orientation, 0, z * TURN_RADPS * dt);
        p.orientation = rotateAboutStageAxis(p.orientation, 1, -x * TURN_RADPS * dt);
        p.orientation = rotateAboutStageAxis(p.orientation, 2, -y * TURN_RADPS * dt);
      } else {
        p.position = [p.position[0] + x * MOVE_MPS * dt, p.position[1] + y * MOVE_MPS * dt,
                      p.position[2] + z * MOVE_MPS * dt];
      }
    });
    const turn = axisKeys(KEYMAP.head.yawLeft, KEYMAP.head.yawRight);
    this.head.orientation = rotateAboutStageAxis(this.head.orientation, shift ? 0 : 1,
                                                 turn * TURN_RADPS * dt);
    const hands = KEYMAP.hands.map((k, i) => this.handInput_(k, i, gamepad));
    return { device: 1, estop: this.estop, head: { ...this.head }, hands };
  }

  handInput_(k, i, gp) {
    const any = (codes) => codes.some((c) => this.keys.has(c));
    const padKeys = [(any(k.padRight) ? 1 : 0) - (any(k.padLeft) ? 1 : 0),
                     (any(k.padUp) ? 1 : 0) - (any(k.padDown) ? 1 : 0)];
    const b = (idx) => gp?.buttons?.[idx] ?? null;
    const value = (idx) => b(idx)?.value ?? 0;
    const pressed = (idx) => b(idx)?.pressed === true;
    const stick = i === 0 ? GAMEPAD.leftStick : GAMEPAD.rightStick;
    const stickXY = gp ? [gp.axes?.[stick[0]] ?? 0, 0 - (gp.axes?.[stick[1]] ?? 0)] : [0, 0];
    const usePadKeys = padKeys[0] !== 0 || padKeys[1] !== 0;
    const pad = usePadKeys ? padKeys.map((v) => v / Math.hypot(...padKeys)) : stickXY;
    const gripButton = i === 0 ? GAMEPAD.leftGrip : GAMEPAD.rightGrip;
    const triggerButton = i === 0 ? GAMEPAD.leftTrigger : GAMEPAD.rightTrigger;
    return {
      ...this.hands[i],
      grip: Math.max(this.keys.has(k.grip) ? 1 : 0, pressed(gripButton) ? 1 : 0),
      trigger: Math.max(this.keys.has(k.trigger) ? 1 : 0, value(triggerButton)),
      pad,
      menu: this.keys.has(k.menu) || pressed(i === 0 ? GAMEPAD.leftMenu : GAMEPAD.rightMenu),
      padPressed: this.keys.has(k.padClick) ||
                  pressed(i === 0 ? GAMEPAD.leftStickClick : GAMEPAD.rightStickClick),
    };
  }
}

/** True when the key is one the rig uses (the page then keeps it from scrolling etc.). */
export function isMapped(code) {
  const codes = new Set([KEYMAP.reset, KEYMAP.estop, KEYMAP.release, KEYMAP.head.yawLeft,
                         KEYMAP.head.yawRight, KEYMAP.head.tracked, 'ShiftLeft', 'ShiftRight']);
  for (const k of KEYMAP.hands) {
    for (const v of Object.values(k)) {
      (Array.isArray(v) ? v : [v]).forEach((c) => codes.add(c));
    }
  }
  return codes.has(code);
}

/** The first connected standard-mapping gamepad of a navigator.getGamepads() list. */
export function firstStandardGamepad(list) {
  for (const g of list ?? []) {
    if (g && g.connected && g.mapping === 'standard') {
      return g;
    }
  }
  return null;
}
