// The one conversion from WebXR poses to the packet's poses. WebXR's reference spaces have
// OpenXR's axes (right-handed, x right, y up, -z forward, metres), so `local-floor` is the
// core's stage frame as it is; only the quaternion's order differs: XRRigidTransform holds
// orientation as (x, y, z, w), the packet as (w, x, y, z) (io::TrackedPose).

/** An XRRigidTransform (or {position, orientation} DOMPointReadOnly-likes) as packet pose:
 *  {position: [x, y, z], orientation: [w, x, y, z]}. */
export function poseFromTransform(t) {
  const p = t.position;
  const q = t.orientation;
  return { position: [p.x, p.y, p.z], orientation: [q.w, q.x, q.y, q.z] };
}

/** An XRPose (or null: the runtime gave none) as a packet pose with its tracked bit, which
 *  means what io::TrackedPose::tracked means: the runtime gave a valid pose this frame
 *  (OpenXR's "valid" location bits). A pose whose position the runtime only estimates
 *  (emulatedPosition: a controller briefly out of its cameras' view, a 3-DoF headset) is
 *  still valid: the head uses only its orientation, and a hand whose estimate jumps is
 *  caught by the core's own tracking-jump check. */
export function trackedPoseFromXRPose(xrPose) {
  if (!xrPose) {
    return { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0] };
  }
  return { tracked: true, ...poseFromTransform(xrPose.transform) };
}
