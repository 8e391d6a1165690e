import { BONE_INDEX } from '../../skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../skeleton/sensorJoints';

/**
 * Part of cue (c): where does a limb bent the impossible way (a knee bent backwards) go wrong?
 * The coverage cue blames the hinge joint (knee, elbow). Whether the end joint (foot, hand) is
 * wrong too depends on how the tracker got there: flipping a bent knee to the other side keeps
 * the foot in place, but bending a straight leg backwards pulls the foot up toward the hip. So
 * the limb's reach (root–end distance) is remembered from the last frame it was trusted and had
 * a possible bend; when the bend becomes impossible and the reach is shorter than that by at
 * least `shortening`, the end joint failed with the hinge.
 *
 * Layout: positions [15×3] metres; coverage [B] scores (≥ 1 = impossible direction); state per
 * limb (LIMBS order); outScore [15] = the limb's coverage score on the end joint, 0 otherwise.
 */
const J = SENSOR_INDEX;
/** Per limb: root, end, lower bone (whose direction is the hinge angle). */
const LIMBS = Int8Array.from([
  J.leftHip, J.leftFoot, BONE_INDEX.leftLowerLeg,
  J.rightHip, J.rightFoot, BONE_INDEX.rightLowerLeg,
  J.leftShoulder, J.leftHand, BONE_INDEX.leftLowerArm,
  J.rightShoulder, J.rightHand, BONE_INDEX.rightLowerArm,
]);
const LIMB_COUNT = LIMBS.length / 3;

/** Per limb: the reach (m) when it was last trusted with a possible bend; 0 = unknown. */
export class HingeMemory {
  readonly reach = new Float32Array(LIMB_COUNT);
  reset(): void {
    this.reach.fill(0);
  }
}

function distance(positions: Float32Array, a: number, b: number): number {
  return Math.hypot(positions[a * 3] - positions[b * 3], positions[a * 3 + 1] - positions[b * 3 + 1], positions[a * 3 + 2] - positions[b * 3 + 2]);
}

/**
 * Writes outScore [15] and learns the reach of limbs that are fine. `trusted` [B]: bones whose
 * defining joints are candidates (the coverage was measured); `candidate` [15].
 */
export function hingeCue(positions: Float32Array, coverage: Float32Array, trusted: Uint8Array, candidate: Uint8Array, shortening: number, memory: HingeMemory, outScore: Float32Array): void {
  outScore.fill(0);
  for (let limb = 0; limb < LIMB_COUNT; limb++) {
    const root = LIMBS[limb * 3];
    const end = LIMBS[limb * 3 + 1];
    const bone = LIMBS[limb * 3 + 2];
    if (candidate[root] !== 1 || candidate[end] !== 1 || trusted[bone] !== 1) continue;
    const reach = distance(positions, root, end);
    if (coverage[bone] < 1) {
      memory.reach[limb] = reach;
      continue;
    }
    if (memory.reach[limb] > 0 && memory.reach[limb] - reach >= shortening) outScore[end] = coverage[bone];
  }
}
