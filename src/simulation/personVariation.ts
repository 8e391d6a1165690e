import { BONE_COUNT, CANONICAL_BONES, REST_END_SITES, REST_OFFSETS, type CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import type { Rng } from './rng';

/**
 * A simulated person's size relative to the canonical skeleton, so that the people in
 * simulated recordings do not all have the database's proportions. `scale` multiplies every
 * bone; `arms`, `legs` and `trunk` multiply their groups on top of it (left and right alike).
 */
export interface BodyProportions {
  /** Overall size factor (0.92–1.08 when drawn). */
  readonly scale: number;
  /** Clavicle, upper arm and forearm lengths (0.96–1.04). */
  readonly arms: number;
  /** Thigh, shin and foot lengths (0.97–1.03); the hips' height and stride follow it. */
  readonly legs: number;
  /** Spine, neck, head, shoulder and pelvis offsets (0.96–1.04). */
  readonly trunk: number;
}

/** The canonical skeleton itself (all factors 1). */
export const CANONICAL_PROPORTIONS: BodyProportions = Object.freeze({ scale: 1, arms: 1, legs: 1, trunk: 1 });

type BoneGroup = 'arms' | 'legs' | 'trunk';

function boneGroup(bone: CanonicalBoneName): BoneGroup {
  if (/(UpperArm|LowerArm|Hand)$/.test(bone)) return 'arms';
  if (/(LowerLeg|Foot|Toes)$/.test(bone)) return 'legs';
  // The upper-leg offset is the pelvis half-width (hips → hip joint): trunk, not leg.
  return 'trunk';
}

const BONE_GROUP: readonly BoneGroup[] = CANONICAL_BONES.map(boneGroup);

/** Draws a person's proportions from the seeded stream (always four draws, in this order). */
export function chooseBodyProportions(rng: Rng): BodyProportions {
  return {
    scale: rng.uniform(0.92, 1.08),
    arms: rng.uniform(0.96, 1.04),
    legs: rng.uniform(0.97, 1.03),
    trunk: rng.uniform(0.96, 1.04),
  };
}

/** The person's bone offsets [B×3], metres (REST_OFFSETS scaled per group). Allocates. */
export function scaledBoneOffsets(proportions: BodyProportions): Float32Array {
  const offsets = new Float32Array(BONE_COUNT * 3);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const factor = proportions.scale * proportions[BONE_GROUP[bone]];
    for (let axis = 0; axis < 3; axis++) offsets[bone * 3 + axis] = REST_OFFSETS[bone * 3 + axis] * factor;
  }
  return offsets;
}

/**
 * The person's bone end sites [B×3], metres in each bone's rest frame (REST_END_SITES scaled with
 * the bone's own group: a hand's finger tips with the arms, the top of the head with the trunk).
 * Sensor profiles place joints along them (a palm point part way to the finger tips). Allocates.
 */
export function scaledEndSites(proportions: BodyProportions): Float32Array {
  const endSites = new Float32Array(BONE_COUNT * 3);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const factor = proportions.scale * proportions[BONE_GROUP[bone]];
    for (let axis = 0; axis < 3; axis++) endSites[bone * 3 + axis] = REST_END_SITES[bone * 3 + axis] * factor;
  }
  return endSites;
}

/**
 * Factor for the root trajectory: the clip's hips height was fitted to canonical legs, so a
 * person with longer legs stands (and strides) proportionally higher (and longer).
 */
export function rootScaleOf(proportions: BodyProportions): number {
  return proportions.scale * proportions.legs;
}
