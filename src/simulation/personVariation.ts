import { BONE_COUNT, CANONICAL_BONES, REST_END_SITES, REST_OFFSETS, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import type { Rng } from '../math/rng';

/**
 * How a simulated person's size differs from the canonical skeleton, so that the people in
 * simulated recordings do not all have the database's proportions. `scale` multiplies every
 * bone; `arms`, `legs` and `trunk` multiply their groups on top of it (left and right alike).
 * (src/synthesis/bodyProportions.ts is something else: the synthesis's estimate of the person.)
 */
export interface PersonVariation {
  /** Overall size factor (0.92–1.08 when drawn). */
  readonly scale: number;
  /** Clavicle, upper arm and forearm lengths (0.96–1.04). */
  readonly arms: number;
  /** Thigh, shin and foot lengths (0.97–1.03); the hips' height and stride follow it. */
  readonly legs: number;
  /** Spine, neck, head, shoulder and pelvis offsets (0.96–1.04). */
  readonly trunk: number;
}

type BoneGroup = 'arms' | 'legs' | 'trunk';

function boneGroup(bone: CanonicalBoneName): BoneGroup {
  if (/(UpperArm|LowerArm|Hand)$/.test(bone)) return 'arms';
  if (/(LowerLeg|Foot|Toes)$/.test(bone)) return 'legs';
  // The upper-leg offset is the pelvis half-width (hips → hip joint): trunk, not leg.
  return 'trunk';
}

const BONE_GROUP: readonly BoneGroup[] = CANONICAL_BONES.map(boneGroup);

/** Draws a person's variation from the seeded stream (always four draws, in this order). */
export function choosePersonVariation(rng: Rng): PersonVariation {
  return {
    scale: rng.uniform(0.92, 1.08),
    arms: rng.uniform(0.96, 1.04),
    legs: rng.uniform(0.97, 1.03),
    trunk: rng.uniform(0.96, 1.04),
  };
}

/** `table` [B×3] (per-bone vectors, metres) scaled per group for the person. Allocates. */
function scaledPerGroup(table: Float32Array, variation: PersonVariation): Float32Array {
  const out = new Float32Array(BONE_COUNT * 3);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const factor = variation.scale * variation[BONE_GROUP[bone]];
    for (let axis = 0; axis < 3; axis++) out[bone * 3 + axis] = table[bone * 3 + axis] * factor;
  }
  return out;
}

/** The person's bone offsets [B×3], metres (REST_OFFSETS scaled per group). Allocates. */
export function scaledBoneOffsets(variation: PersonVariation): Float32Array {
  return scaledPerGroup(REST_OFFSETS, variation);
}

/**
 * The person's bone end sites [B×3], metres in each bone's rest frame (REST_END_SITES scaled with
 * the bone's own group: a hand's finger tips with the arms, the top of the head with the trunk).
 * Sensor profiles place joints along them (a palm point part way to the finger tips). Allocates.
 */
export function scaledEndSites(variation: PersonVariation): Float32Array {
  return scaledPerGroup(REST_END_SITES, variation);
}

/**
 * Factor for the root trajectory: the clip's hips height was fitted to canonical legs, so a
 * person with longer legs stands (and strides) proportionally higher (and longer).
 */
export function rootScaleOf(variation: PersonVariation): number {
  return variation.scale * variation.legs;
}
