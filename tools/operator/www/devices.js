// Which controller the operator holds and how its xr-standard gamepad becomes the core's raw
// hand input (io::ControllerInput; the thresholds and the rest of the mapping are the core's,
// firmware/control/input_mapping.hpp). The controller is recognised by the WebXR input
// profile ids (XRInputSource.profiles, most specific first), and the gamepad layout is read
// from the input-profile registry's JSON (@webxr-input-profiles/registry, dist/profiles),
// so the button and axis indices are the registry's, not guesses:
//
// - HTC Vive wand ("htc-vive") -> device 0 (kViveWand): trigger and grip as 0 or 1 (their
//   click), the touchpad's position and click. The wand's menu button is reserved by the
//   runtime (the registry marks it so; browsers do not expose it), so the page's menu is a
//   click in the touchpad's centre (|pad| < VIVE_MENU_RADIUS): a centre click drives
//   nothing (inside the core's pad dead zone, 0.15, and its direction margin, 0.2), so it
//   is free. Such a click is the menu and not a pad click. Both centre clicks held are the
//   Vive e-stop gesture (both menus).
// - Meta Quest 3 Touch Plus ("meta-quest-touch-plus", "meta-quest-touch-plus-v2") and Quest
//   Touch ("oculus-touch-v3") -> device 1 (kQuest3): analog trigger and grip values, the
//   thumbstick's position, its click as the pad click (both clicks held: the Quest e-stop
//   gesture). Menu: left Y or the left menu button (the three-line one); right B, since
//   the right controller's only other button (Meta) belongs to the system.
// - Any other controller -> device 1 with the same reading (the thumbstick, or the touchpad
//   when there is none); menu: the components "menu", "y-button" or "b-button" it has
//   (none: no homing; the e-stop gesture of device 1, both stick clicks, still works).

export const DeviceKind = Object.freeze({ VIVE: 'vive', QUEST: 'quest', GENERIC: 'generic' });

export const VIVE_PROFILE_IDS = Object.freeze(['htc-vive']);
export const QUEST_PROFILE_IDS = Object.freeze(
  ['meta-quest-touch-plus', 'meta-quest-touch-plus-v2', 'oculus-touch-v3']);
/** Vive: a pad click nearer the centre than this [pad units] is the menu. */
export const VIVE_MENU_RADIUS = 0.25;
/** Components that act as the menu, where a layout has them. */
export const MENU_COMPONENT_IDS = Object.freeze(['menu', 'y-button', 'b-button']);

const DEVICE_OF = { [DeviceKind.VIVE]: 0, [DeviceKind.QUEST]: 1, [DeviceKind.GENERIC]: 1 };

/**
 * The device of a controller from its profile ids: the first id that names a Vive wand or a
 * Quest controller decides; otherwise the generic xr-standard fallback.
 * Returns {kind, device (0|1), profileId (the deciding id, or the first one, or null)}.
 */
export function detectDevice(profiles) {
  const ids = Array.isArray(profiles) ? profiles : [];
  for (const id of ids) {
    if (VIVE_PROFILE_IDS.includes(id)) {
      return { kind: DeviceKind.VIVE, device: 0, profileId: id };
    }
    if (QUEST_PROFILE_IDS.includes(id)) {
      return { kind: DeviceKind.QUEST, device: 1, profileId: id };
    }
  }
  return { kind: DeviceKind.GENERIC, device: 1, profileId: ids[0] ?? null };
}

/** A profile's layout for one hand ('left' | 'right' | 'none'), or null. */
export function profileLayout(profileJson, handedness) {
  const layouts = profileJson?.layouts ?? {};
  for (const key of Object.keys(layouts)) {
    if (key.split('-').includes(handedness)) {
      return layouts[key];
    }
  }
  return null;
}

/** The xr-standard indices the WebXR Gamepads Module fixes, for a controller whose layout
 *  the registry does not have: trigger 0, squeeze 1, touchpad 2, thumbstick 3, touchpad
 *  axes 0-1, thumbstick axes 2-3. */
export const XR_STANDARD_LAYOUT = Object.freeze({
  gamepad: {
    mapping: 'xr-standard',
    buttons: ['xr-standard-trigger', 'xr-standard-squeeze', 'xr-standard-touchpad',
              'xr-standard-thumbstick'],
    axes: [{ componentId: 'xr-standard-touchpad', axis: 'x-axis' },
           { componentId: 'xr-standard-touchpad', axis: 'y-axis' },
           { componentId: 'xr-standard-thumbstick', axis: 'x-axis' },
           { componentId: 'xr-standard-thumbstick', axis: 'y-axis' }],
  },
});

/**
 * The gamepad indices of one hand: {kind, device, trigger, squeeze, padButton, padX, padY,
 * menuButtons, viveCentreMenu} (-1: the controller has none), from a registry layout (or
 * XR_STANDARD_LAYOUT).
 */
export function mappingFromLayout(kind, layout) {
  const gp = layout?.gamepad ?? XR_STANDARD_LAYOUT.gamepad;
  const buttons = gp.buttons ?? [];
  const axes = gp.axes ?? [];
  const button = (id) => buttons.indexOf(id);
  const axis = (id, which) => axes.findIndex((a) => a && a.componentId === id && a.axis === which);
  const stick = button('xr-standard-thumbstick') >= 0 ? 'xr-standard-thumbstick' : null;
  const pad = kind === DeviceKind.VIVE || stick === null ? 'xr-standard-touchpad' : stick;
  return {
    kind,
    device: DEVICE_OF[kind],
    trigger: button('xr-standard-trigger'),
    squeeze: button('xr-standard-squeeze'),
    padButton: button(pad),
    padX: axis(pad, 'x-axis'),
    padY: axis(pad, 'y-axis'),
    menuButtons: MENU_COMPONENT_IDS.map(button).filter((i) => i >= 0),
    viveCentreMenu: kind === DeviceKind.VIVE,
  };
}

/**
 * One hand's raw buttons and pad from a Gamepad (or null: all released) through a mapping:
 * {grip, trigger, pad: [x right, y up], menu, padPressed}. The Gamepad API's y axis points
 * down; the packet's up.
 */
export function readHand(gamepad, mapping) {
  const buttons = gamepad?.buttons ?? [];
  const axes = gamepad?.axes ?? [];
  const b = (i) => (i >= 0 && i < buttons.length ? buttons[i] : null);
  const pressed = (i) => b(i)?.pressed === true;
  const value = (i) => (b(i) ? b(i).value : 0);
  const axis = (i) => (i >= 0 && i < axes.length ? axes[i] : 0);
  const pad = [axis(mapping.padX), 0 - axis(mapping.padY)];  // 0 - v: never -0
  const menuButton = mapping.menuButtons.some(pressed);
  const click = pressed(mapping.padButton);
  if (mapping.viveCentreMenu) {
    const centre = Math.hypot(pad[0], pad[1]) < VIVE_MENU_RADIUS;
    return {
      grip: pressed(mapping.squeeze) ? 1 : 0,
      trigger: pressed(mapping.trigger) ? 1 : 0,
      pad,
      menu: menuButton || (click && centre),
      padPressed: click && !centre,
    };
  }
  return {
    grip: value(mapping.squeeze),
    trigger: value(mapping.trigger),
    pad,
    menu: menuButton,
    padPressed: click,
  };
}

/**
 * The input-profile registry: `loadJson(path)` resolves to the parsed JSON of a file under
 * the registry's dist/ (the page: fetch from /vendor/registry/; the tests: node_modules).
 * mappingFor() walks a controller's profile ids, most specific first, to the first one the
 * registry has, and caches what it read.
 */
export class ProfileRegistry {
  constructor(loadJson) {
    this.loadJson_ = loadJson;
    this.list_ = null;
    this.profiles_ = new Map();
  }

  /** {profileId, json} of the first of `profiles` the registry lists, or null. */
  async resolve(profiles) {
    if (this.list_ === null) {
      this.list_ = await this.loadJson_('profilesList.json');
    }
    for (const id of profiles ?? []) {
      const entry = this.list_[id];
      if (!entry || entry.deprecated) {
        continue;
      }
      if (!this.profiles_.has(id)) {
        this.profiles_.set(id, await this.loadJson_(`profiles/${entry.path}`));
      }
      return { profileId: id, json: this.profiles_.get(id) };
    }
    return null;
  }

  /**
   * The mapping of a controller with these profile ids held in `handedness`: the device from
   * the ids (detectDevice), the indices from the registry's layout (XR_STANDARD_LAYOUT when
   * the registry has none of the ids or cannot be read). Adds `registryProfileId`.
   */
  async mappingFor(profiles, handedness) {
    const d = detectDevice(profiles);
    let found = null;
    try {
      found = await this.resolve(profiles);
    } catch {
      found = null;  // the registry unreadable: the fixed xr-standard indices still work
    }
    const layout = found ? profileLayout(found.json, handedness) : null;
    return { ...mappingFromLayout(d.kind, layout), registryProfileId: layout ? found.profileId : null };
  }
}
