import { SENSOR_INDEX } from '../../skeleton/sensorJoints';
import { restSensorDistance } from '../../skeleton/restPose';

/**
 * Cue (d), interference between body parts (method.md §2.2): a depth tracker that loses an arm
 * in front of the body merges it into the nearest surface, at full confidence. The body parts
 * are capsules (a segment with a radius): the torso (neck–torso–mid-hip), the hips (left hip–
 * right hip) and, for limb–limb crossing, the other forearm and the thighs. An elbow or a hand
 * closer to a capsule's axis than its radius is inside the body, where no real elbow or hand
 * can be. Radii are for a person of canonical size and scale with the person (BodyProportions).
 *
 * Layout: positions [15×3] canonical metres; candidate [15]; outScore [15] = radius / distance
 * of the deepest capsule the joint is in or near (≥ 1 = inside), 0 for the joints not tested.
 */
export interface InterferenceSettings {
  readonly torsoRadius: number;
  readonly hipRadius: number;
  /** 0 turns the limb–limb test off. */
  readonly limbRadius: number;
}

const J = SENSOR_INDEX;
const TESTED = Int8Array.from([J.leftElbow, J.rightElbow, J.leftHand, J.rightHand]);
const midHip = new Float64Array(3);
const hipStart = new Float64Array(3);
const hipEnd = new Float64Array(3);
/** Half the distance between the hip joints of the canonical skeleton, metres. */
const CANONICAL_HALF_HIP_WIDTH = restSensorDistance(J.leftHip, J.rightHip) / 2;

/** Distance from point q to the segment a–b (all [x,y,z] at the given offsets). */
export function pointSegmentDistance(q: ArrayLike<number>, qo: number, a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2];
  const abx = b[bo] - ax, aby = b[bo + 1] - ay, abz = b[bo + 2] - az;
  const aqx = q[qo] - ax, aqy = q[qo + 1] - ay, aqz = q[qo + 2] - az;
  const lengthSq = abx * abx + aby * aby + abz * abz;
  let t = lengthSq > 1e-12 ? (aqx * abx + aqy * aby + aqz * abz) / lengthSq : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return Math.hypot(aqx - t * abx, aqy - t * aby, aqz - t * abz);
}

function ratio(radius: number, distance: number): number {
  return radius / Math.max(distance, 1e-6);
}

/** Writes outScore [15] (see above). Pure, allocates nothing. `scale` = the person's size. */
export function interferenceCue(positions: Float32Array, candidate: Uint8Array, scale: number, settings: InterferenceSettings, outScore: Float32Array): void {
  outScore.fill(0);
  const hipsKnown = candidate[J.leftHip] === 1 && candidate[J.rightHip] === 1;
  if (hipsKnown) {
    for (let axis = 0; axis < 3; axis++) midHip[axis] = (positions[J.leftHip * 3 + axis] + positions[J.rightHip * 3 + axis]) / 2;
    // The hips capsule is the pelvis, centred between the hip joints and as wide as a canonical
    // pelvis of the person's size, along the sensed hip line: trackers put their hip joints at
    // different widths (Kinect v1's 25 % outside the joint centres), and a capsule between them
    // held a Kinect v1 elbow hanging beside the hip (docs/reliability.md, "(d) Interference").
    const hx = positions[J.leftHip * 3] - positions[J.rightHip * 3];
    const hy = positions[J.leftHip * 3 + 1] - positions[J.rightHip * 3 + 1];
    const hz = positions[J.leftHip * 3 + 2] - positions[J.rightHip * 3 + 2];
    const half = (CANONICAL_HALF_HIP_WIDTH * scale) / Math.max(Math.hypot(hx, hy, hz), 1e-6);
    hipStart[0] = midHip[0] + hx * half;
    hipStart[1] = midHip[1] + hy * half;
    hipStart[2] = midHip[2] + hz * half;
    hipEnd[0] = midHip[0] - hx * half;
    hipEnd[1] = midHip[1] - hy * half;
    hipEnd[2] = midHip[2] - hz * half;
  }
  const torsoRadius = settings.torsoRadius * scale;
  const hipRadius = settings.hipRadius * scale;
  const limbRadius = settings.limbRadius * scale;
  for (let k = 0; k < TESTED.length; k++) {
    const j = TESTED[k];
    if (candidate[j] !== 1) continue;
    const p = j * 3;
    let score = 0;
    if (candidate[J.torso] === 1) {
      if (candidate[J.neck] === 1) score = Math.max(score, ratio(torsoRadius, pointSegmentDistance(positions, p, positions, J.neck * 3, positions, J.torso * 3)));
      if (hipsKnown) score = Math.max(score, ratio(torsoRadius, pointSegmentDistance(positions, p, positions, J.torso * 3, midHip, 0)));
    }
    if (hipsKnown) score = Math.max(score, ratio(hipRadius, pointSegmentDistance(positions, p, hipStart, 0, hipEnd, 0)));
    if (limbRadius > 0 && (j === J.leftHand || j === J.rightHand)) {
      // The other forearm, and both thighs.
      const otherElbow = j === J.leftHand ? J.rightElbow : J.leftElbow;
      const otherHand = j === J.leftHand ? J.rightHand : J.leftHand;
      if (candidate[otherElbow] === 1 && candidate[otherHand] === 1) {
        score = Math.max(score, ratio(limbRadius, pointSegmentDistance(positions, p, positions, otherElbow * 3, positions, otherHand * 3)));
      }
      if (candidate[J.leftHip] === 1 && candidate[J.leftKnee] === 1) score = Math.max(score, ratio(limbRadius, pointSegmentDistance(positions, p, positions, J.leftHip * 3, positions, J.leftKnee * 3)));
      if (candidate[J.rightHip] === 1 && candidate[J.rightKnee] === 1) score = Math.max(score, ratio(limbRadius, pointSegmentDistance(positions, p, positions, J.rightHip * 3, positions, J.rightKnee * 3)));
    }
    outScore[j] = score;
  }
}

/**
 * Forearm length score under which a forearm still "fits" (a quarter of the length tolerance):
 * higher catches more merged elbows and pulls in more true ones (docs/evaluation.md, "Tuning").
 */
export const MERGED_FOREARM_FIT = 0.25;

/**
 * An arm merged into the body is pulled in as a whole: when a hand is inside a capsule and its
 * forearm still has its length (length score < MERGED_FOREARM_FIT), the elbow came with it, because the
 * true elbow and a hand moved onto the body would not keep the forearm's length. Raises the
 * elbow's score in `score` [15] to the hand's. Allocates nothing.
 *
 * @param jumped [15] joints a jump or swap explains (a hand that jumped into the hip pulls nothing)
 * @param leftForearmLengthScore the elbow–hand length score, left (and right)
 */
export function mergedArmCue(score: Float32Array, candidate: Uint8Array, jumped: Uint8Array, leftForearmLengthScore: number, rightForearmLengthScore: number): void {
  for (let side = 0; side < 2; side++) {
    const hand = side === 0 ? J.leftHand : J.rightHand;
    const elbow = side === 0 ? J.leftElbow : J.rightElbow;
    const forearm = side === 0 ? leftForearmLengthScore : rightForearmLengthScore;
    if (candidate[hand] !== 1 || candidate[elbow] !== 1 || jumped[hand] === 1 || score[hand] < 1 || forearm >= MERGED_FOREARM_FIT) continue;
    if (score[hand] > score[elbow]) score[elbow] = score[hand];
  }
}
