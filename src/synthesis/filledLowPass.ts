import { Quaternion } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../skeleton/canonicalSkeleton';

/**
 * A first-order low-pass on the trunk and leg bones the synthesis fills from stored motion.
 * Segments step and sway, and each switch of segment, even inertialized, moves the filled legs
 * more than a person who stands does: in privacy mode, where hips, spine and legs are all filled,
 * the knees and feet jittered 2.1–2.7 × the truth's on held-out recordings. Each filled bone's
 * local rotation is slerped from last frame's output towards this frame's by
 * α = 1 − e^(−2π·fc·dt) (cutoff FILLED_LOW_PASS_HZ, chosen on seed base 1000, docs/evaluation.md,
 * "Privacy"). Bones taken from the sensor are never filtered (their smoothing is the joints').
 */
export const FILLED_LOW_PASS_HZ = 2;

const B = BONE_INDEX;
/** [B] 1 for the bones the low-pass applies to when they are filled: the trunk below the neck and the legs. */
export const FILLED_LOW_PASS_BONE: Uint8Array = Uint8Array.from({ length: BONE_COUNT }, (_, bone) =>
  [B.hips, B.spine, B.chest, B.upperChest, B.leftUpperLeg, B.leftLowerLeg, B.leftFoot, B.leftToes, B.rightUpperLeg, B.rightLowerLeg, B.rightFoot, B.rightToes].includes(bone as never) ? 1 : 0,
);

const kept = new Quaternion();
const next = new Quaternion();

/**
 * rotations[bone] ← slerp(previous[bone], rotations[bone], α) for a cutoff of `cutoffHz` over
 * `dt` seconds ([B×4] local rotations, x, y, z, w). Allocates nothing.
 */
export function lowPassRotation(previous: Float32Array, rotations: Float32Array, bone: number, cutoffHz: number, dt: number): void {
  const o = bone * 4;
  kept.fromArray(previous as unknown as number[], o);
  next.fromArray(rotations as unknown as number[], o);
  kept.slerp(next, 1 - Math.exp(-2 * Math.PI * cutoffHz * dt)).normalize().toArray(rotations as unknown as number[], o);
}
