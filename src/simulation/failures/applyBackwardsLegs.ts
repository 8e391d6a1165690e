import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import type { BackwardsLegsEpisode, Side } from '../failureEpisode';
import { bodyAxes, moveJointTo, rampWeight, type SensorFrameState } from '../sensorFrameState';

const axes = new Float64Array(6);
const knee = new Float64Array(3);
const foot = new Float64Array(3);

/**
 * The wrong-way leg for one frame, noise-free, mm: the knee reflected to behind the hip–foot
 * line, so the knee bends backwards by φ = max(true flexion, minimum). Thigh and shin keep
 * their lengths, so for a nearly straight leg the foot moves up along the hip–foot line.
 * Writes the knee into outKnee and the foot into outFoot. Exported for the tests.
 */
export function backwardsLegPose(truth: Float64Array, side: Side, minimumBendDegrees: number, outKnee: Float64Array, outFoot: Float64Array): void {
  const h = (side === 'left' ? SENSOR_INDEX.leftHip : SENSOR_INDEX.rightHip) * 3;
  const k = (side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee) * 3;
  const f = (side === 'left' ? SENSOR_INDEX.leftFoot : SENSOR_INDEX.rightFoot) * 3;
  bodyAxes(truth, axes);
  const thigh = Math.hypot(truth[k] - truth[h], truth[k + 1] - truth[h + 1], truth[k + 2] - truth[h + 2]);
  const shin = Math.hypot(truth[f] - truth[k], truth[f + 1] - truth[k + 1], truth[f + 2] - truth[k + 2]);
  let cosFlexion = 0;
  for (let axis = 0; axis < 3; axis++) cosFlexion += ((truth[k + axis] - truth[h + axis]) / thigh) * ((truth[f + axis] - truth[k + axis]) / shin);
  const flexion = Math.acos(Math.min(1, Math.max(-1, cosFlexion)));
  const bend = Math.max(flexion, (minimumBendDegrees * Math.PI) / 180);
  const reach = Math.sqrt(thigh * thigh + shin * shin + 2 * thigh * shin * Math.cos(bend));
  // Unit hip → foot direction d, and b: "backwards" (−forward) made perpendicular to d.
  const dx = truth[f] - truth[h];
  const dy = truth[f + 1] - truth[h + 1];
  const dz = truth[f + 2] - truth[h + 2];
  const dLength = Math.hypot(dx, dy, dz);
  const d = [dx / dLength, dy / dLength, dz / dLength];
  const along = -(axes[3] * d[0] + axes[4] * d[1] + axes[5] * d[2]);
  let b = [-axes[3] - along * d[0], -axes[4] - along * d[1], -axes[5] - along * d[2]];
  const bLength = Math.hypot(b[0], b[1], b[2]);
  // A leg pointing straight forward or back has no "behind"; bend it downwards instead.
  b = bLength > 1e-6 ? b.map((value) => value / bLength) : [0, -1, 0];
  const cosHip = Math.min(1, Math.max(-1, (thigh * thigh + reach * reach - shin * shin) / (2 * thigh * reach)));
  const sinHip = Math.sqrt(1 - cosHip * cosHip);
  for (let axis = 0; axis < 3; axis++) {
    outKnee[axis] = truth[h + axis] + d[axis] * thigh * cosHip + b[axis] * thigh * sinHip;
    outFoot[axis] = truth[h + axis] + d[axis] * reach;
  }
}

/** Applies frame `index` of a backwards-legs episode (ramped in and out over 3 frames). */
export function applyBackwardsLegs(episode: BackwardsLegsEpisode, index: number, state: SensorFrameState): void {
  const weight = rampWeight(index, episode.frames);
  const t = state.truth;
  for (const side of episode.sides) {
    backwardsLegPose(t, side, episode.minimumBendDegrees, knee, foot);
    const k = side === 'left' ? SENSOR_INDEX.leftKnee : SENSOR_INDEX.rightKnee;
    const f = side === 'left' ? SENSOR_INDEX.leftFoot : SENSOR_INDEX.rightFoot;
    moveJointTo(state, k, t[k * 3] + weight * (knee[0] - t[k * 3]), t[k * 3 + 1] + weight * (knee[1] - t[k * 3 + 1]), t[k * 3 + 2] + weight * (knee[2] - t[k * 3 + 2]));
    moveJointTo(state, f, t[f * 3] + weight * (foot[0] - t[f * 3]), t[f * 3 + 1] + weight * (foot[1] - t[f * 3 + 1]), t[f * 3 + 2] + weight * (foot[2] - t[f * 3 + 2]));
  }
}
