import { Quaternion } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../skeleton/canonicalSkeleton';

/**
 * Half-life of the pull of a filled arm bone towards its last reliable local rotation, seconds.
 * Chosen with `npm run eval:heldout -- --seed-base 2000` (docs/evaluation.md, "Tuning"): 0.35,
 * 0.5, 0.75 and 1 s all lower the filled error of the arm scenarios; 0.5 s lowers it most over
 * occlusion, interference, swap and mixed together.
 */
export const ARM_HOLD_HALF_LIFE = 0.5;

const B = BONE_INDEX;
/** [B] 1 for the bones a filled arm holds: upper arm, forearm and hand of each side. */
export const ARM_HOLD_BONES: Uint8Array = Uint8Array.from({ length: BONE_COUNT }, (_, bone) =>
  [B.leftUpperArm, B.leftLowerArm, B.leftHand, B.rightUpperArm, B.rightLowerArm, B.rightHand].includes(bone) ? 1 : 0,
);

/**
 * Weight of the last reliable rotation `age` seconds after the bone was last sensed: 1 at 0,
 * halving every `halfLife` seconds; 0 for a bone never sensed (age Infinity).
 */
export function holdWeight(age: number, halfLife: number): number {
  if (!(age < Infinity)) return 0;
  return Math.pow(0.5, Math.max(0, age) / halfLife);
}

/**
 * The last reliable local rotation of every bone and how long ago it was sensed. A filled arm
 * bone's segment rotation is pulled towards it (slerp by holdWeight), so an arm that stops being
 * reliable stays near where it was last seen and only drifts to the segment's arm over a few
 * half-lives, instead of taking whatever arm the segment chosen for the rest of the body has
 * (raised overhead while the sensor last saw it at the chest). Layout: rotations [B×4] local
 * x,y,z,w; age [B] seconds. No allocation per frame.
 */
export class ReliablePoseHold {
  /** [B×4] local rotation of each bone the last frame it was sensed. */
  readonly rotations = new Float32Array(BONE_COUNT * 4);
  /** [B] seconds since each bone was last sensed; Infinity for one never sensed. */
  readonly age = new Float32Array(BONE_COUNT).fill(Infinity);

  /** Forgets every bone (a new user). */
  reset(): void {
    this.age.fill(Infinity);
  }

  /** Bone `bone` was sensed this frame with local rotation `rotations[offset..offset+3]`. */
  remember(bone: number, rotations: ArrayLike<number>, offset: number): void {
    for (let c = 0; c < 4; c++) this.rotations[bone * 4 + c] = rotations[offset + c];
    this.age[bone] = 0;
  }

  /** One more frame of `dt` seconds without bone `bone` sensed. */
  advance(bone: number, dt: number): void {
    this.age[bone] += dt;
  }

  /**
   * target[offset..] ← slerp(target, last reliable rotation of `bone`, weight), in place
   * (weight 0 leaves the target as it is, 1 gives the held rotation).
   */
  pull(bone: number, target: Float32Array, offset: number, weight: number): void {
    if (weight <= 0) return;
    Quaternion.slerpFlat(target as unknown as number[], offset, target as unknown as number[], offset, this.rotations as unknown as number[], bone * 4, Math.min(1, weight));
  }
}
