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

/** An XRPose (or null: the runtime gave none) as a packet pose with its tracked bit. A pose
 *  whose position the runtime only estimates (emulatedPosition: a controller out of its
 *  cameras' view, a 3-DoF fallback) is not tracked: the core then holds that arm or the
 *  head, rather than follow a guess. */
export function trackedPoseFromXRPose(xrPose) {
  if (!xrPose) {
    return { tracked: false, position: [0, 0, 0], orientation: [1, 0, 0, 0] };
  }
  return { tracked: !xrPose.emulatedPosition, ...poseFromTransform(xrPose.transform) };
}
