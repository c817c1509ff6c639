// The headset's view (three.js): the immersive session, a panel carrying the operator's GUI
// (the same canvas the desktop shows) that follows the view at arm's length, and the frame
// loop that reads the input once per XR frame (72-120 Hz, the headset's rate).

import * as THREE from 'three';
import { PANEL_HEIGHT, PANEL_WIDTH } from './gui.js';
import { REFERENCE_SPACE, requestXrSession } from './xr_input.js';

/** Panel size [m] and distance from the eyes [m]. */
export const PANEL_WIDTH_M = 1.6;
export const PANEL_DISTANCE_M = 1.4;
/** How fast the panel catches up with the view [1/s]. */
const FOLLOW_RATE = 3;

export class XrView {
  /**
   * panelCanvas: the GUI's canvas (its content becomes the panel's texture);
   * onFrame(frame, refSpace): called in every XR frame; onEnd(): the session ended.
   */
  constructor(panelCanvas, onFrame, onEnd) {
    this.onFrame_ = onFrame;
    this.onEnd_ = onEnd;
    this.renderer_ = new THREE.WebGLRenderer({ antialias: true, alpha: true });
    this.renderer_.xr.enabled = true;
    this.renderer_.xr.setReferenceSpaceType(REFERENCE_SPACE);
    this.renderer_.domElement.classList.add('xr-canvas');
    this.scene_ = new THREE.Scene();
    this.camera_ = new THREE.PerspectiveCamera(70, 1, 0.05, 100);
    this.texture_ = new THREE.CanvasTexture(panelCanvas);
    this.texture_.colorSpace = THREE.SRGBColorSpace;
    const h = PANEL_WIDTH_M * PANEL_HEIGHT / PANEL_WIDTH;
    this.panel_ = new THREE.Mesh(new THREE.PlaneGeometry(PANEL_WIDTH_M, h),
                                 new THREE.MeshBasicMaterial({ map: this.texture_,
                                                               transparent: true }));
    this.panel_.position.set(0, 1.5, -PANEL_DISTANCE_M);
    this.scene_.add(this.panel_);
    this.session_ = null;
    this.lastT_ = null;
    this.placed_ = false;
  }

  get session() {
    return this.session_;
  }

  /** Starts an immersive session of `mode` ('immersive-vr' | 'immersive-ar'). */
  async start(mode) {
    const session = await requestXrSession(mode);
    this.session_ = session;
    this.placed_ = false;
    // Passthrough shows through where nothing is drawn (AR); VR gets a dark room.
    this.scene_.background = mode === 'immersive-ar' ? null : new THREE.Color(0x101010);
    session.addEventListener('end', () => {
      this.renderer_.setAnimationLoop(null);
      this.session_ = null;
      this.onEnd_();
    });
    await this.renderer_.xr.setSession(session);
    this.renderer_.setAnimationLoop((t, frame) => this.loop_(t, frame));
    return session;
  }

  async stop() {
    if (this.session_) {
      await this.session_.end();
    }
  }

  /** The GUI canvas changed: upload it at the next frame. */
  panelChanged() {
    this.texture_.needsUpdate = true;
  }

  loop_(t, frame) {
    if (!frame) {
      return;
    }
    const dt = this.lastT_ === null ? 0 : Math.min(0.1, (t - this.lastT_) / 1000);
    this.lastT_ = t;
    this.onFrame_(frame, this.renderer_.xr.getReferenceSpace());
    this.follow_(dt);
    this.renderer_.render(this.scene_, this.camera_);
  }

  // Eases the panel toward a point straight ahead of the eyes, level, facing them.
  follow_(dt) {
    const cam = this.renderer_.xr.getCamera();
    const eye = new THREE.Vector3().setFromMatrixPosition(cam.matrixWorld);
    const fwd = new THREE.Vector3(0, 0, -1).applyQuaternion(
      new THREE.Quaternion().setFromRotationMatrix(cam.matrixWorld));
    fwd.y = 0;
    if (fwd.lengthSq() < 1e-6) {
      return;  // looking straight up or down: keep the panel where it is
    }
    fwd.normalize();
    const target = eye.clone().addScaledVector(fwd, PANEL_DISTANCE_M);
    target.y = eye.y - 0.1;
    const k = this.placed_ ? 1 - Math.exp(-FOLLOW_RATE * dt) : 1;
    this.placed_ = true;
    this.panel_.position.lerp(target, k);
    this.panel_.lookAt(eye.x, this.panel_.position.y, eye.z);
  }
}
