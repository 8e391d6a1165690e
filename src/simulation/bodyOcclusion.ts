import { SENSOR_INDEX, SENSOR_JOINT_COUNT, type SensorJointName } from '../skeleton/sensorJoints';

/**
 * Which joints of one person another person's body hides from the sensor.
 *
 * The occluding body is a set of capsules between its true joints (radius in mm, about the
 * half-width of an adult's body part). The sensor is a pinhole at the origin looking along +z,
 * so a point is seen at (x/z, y/z); a capsule covers the points whose view ray passes within
 * its radius (taken at the capsule's depth there) of its axis. A joint is hidden when its view
 * ray passes through a capsule of the other person and the joint lies more than
 * `depthMarginMm` behind that capsule's axis (the body's own thickness: a hand held beside the
 * other's chest is not hidden by it). Works on truth positions, so it is noise-free and the
 * same for every sensor profile.
 */
export const BODY_CAPSULES: readonly { readonly from: SensorJointName; readonly to: SensorJointName; readonly radiusMm: number }[] = Object.freeze([
  { from: 'head', to: 'neck', radiusMm: 100 },
  { from: 'leftShoulder', to: 'rightShoulder', radiusMm: 90 },
  { from: 'neck', to: 'torso', radiusMm: 150 },
  { from: 'leftShoulder', to: 'leftHip', radiusMm: 80 },
  { from: 'rightShoulder', to: 'rightHip', radiusMm: 80 },
  { from: 'torso', to: 'leftHip', radiusMm: 120 },
  { from: 'torso', to: 'rightHip', radiusMm: 120 },
  { from: 'leftHip', to: 'rightHip', radiusMm: 110 },
  { from: 'leftShoulder', to: 'leftElbow', radiusMm: 55 },
  { from: 'rightShoulder', to: 'rightElbow', radiusMm: 55 },
  { from: 'leftElbow', to: 'leftHand', radiusMm: 45 },
  { from: 'rightElbow', to: 'rightHand', radiusMm: 45 },
  { from: 'leftHip', to: 'leftKnee', radiusMm: 80 },
  { from: 'rightHip', to: 'rightKnee', radiusMm: 80 },
  { from: 'leftKnee', to: 'leftFoot', radiusMm: 60 },
  { from: 'rightKnee', to: 'rightFoot', radiusMm: 60 },
]);

/** How far behind a capsule's axis a joint must be to count as behind that body part, mm. */
export const OCCLUSION_DEPTH_MARGIN_MM = 100;

const CAPSULE_FROM = Int8Array.from(BODY_CAPSULES, (capsule) => SENSOR_INDEX[capsule.from]);
const CAPSULE_TO = Int8Array.from(BODY_CAPSULES, (capsule) => SENSOR_INDEX[capsule.to]);
const CAPSULE_RADIUS = Float64Array.from(BODY_CAPSULES, (capsule) => capsule.radiusMm);

/**
 * Sets hidden[j] = 1 for every joint of `target` that the body `occluder` hides (leaves the
 * other entries as they are, so calls for several occluders accumulate). Both poses are [15×3] mm
 * sensor space, read at `targetOffset` / `occluderOffset` (float index of joint 0). Returns how
 * many joints this occluder hides. Allocates nothing.
 */
export function markHiddenJoints(target: Float64Array, targetOffset: number, occluder: Float64Array, occluderOffset: number, hidden: Uint8Array): number {
  let count = 0;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const p = targetOffset + j * 3;
    if (isBehindBody(target[p], target[p + 1], target[p + 2], occluder, occluderOffset)) {
      hidden[j] = 1;
      count++;
    }
  }
  return count;
}

/** Whether the point (x, y, z) mm lies behind a capsule of the body at `offset` in `body`. */
function isBehindBody(x: number, y: number, z: number, body: Float64Array, offset: number): boolean {
  if (z <= 0) return false;
  const u = x / z;
  const v = y / z;
  for (let c = 0; c < CAPSULE_RADIUS.length; c++) {
    const a = offset + CAPSULE_FROM[c] * 3;
    const b = offset + CAPSULE_TO[c] * 3;
    const za = body[a + 2];
    const zb = body[b + 2];
    if (za <= 0 || zb <= 0) continue;
    const ua = body[a] / za;
    const va = body[a + 1] / za;
    const du = body[b] / zb - ua;
    const dv = body[b + 1] / zb - va;
    const lengthSq = du * du + dv * dv;
    const t = lengthSq > 0 ? Math.min(1, Math.max(0, ((u - ua) * du + (v - va) * dv) / lengthSq)) : 0;
    const depth = za + t * (zb - za);
    if (z <= depth + OCCLUSION_DEPTH_MARGIN_MM) continue;
    const radius = CAPSULE_RADIUS[c] / depth;
    const eu = u - (ua + t * du);
    const ev = v - (va + t * dv);
    if (eu * eu + ev * ev < radius * radius) return true;
  }
  return false;
}
