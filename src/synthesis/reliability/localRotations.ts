import { Quaternion } from 'three';
import { BONE_COUNT, BONE_PARENT } from '../../skeleton/canonicalSkeleton';
import { headingOf, removeHeading } from '../../math/heading';
import type { CanonicalObservation } from '../toCanonical';

const parentWorld = new Quaternion();
const boneWorld = new Quaternion();
const meanRotation = new Quaternion();

/**
 * Local rotations of the bones an observation determines (the form the database's limits and
 * coverage are measured in): local = parentWorld⁻¹ · world. A parent the sensor never
 * determines (the shoulders between upperChest and the upper arms) gets its database mean
 * local rotation on top of its own sensed parent. The root (hips) keeps its world rotation,
 * as in the database.
 *
 * Writes outLocal [B×4] x,y,z,w and outValid [B] (1 where the local rotation is known).
 * Pure, allocates nothing.
 *
 * @param meanLocal [B×4] database mean local rotations (reliabilityPriors).
 */
export function observedLocalRotations(observation: CanonicalObservation, meanLocal: Float32Array, outLocal: Float32Array, outValid: Uint8Array): void {
  const world = observation.worldRotations;
  const sensed = observation.boneSensed;
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    outValid[bone] = 0;
    if (sensed[bone] !== 1) continue;
    const parent = BONE_PARENT[bone];
    if (parent < 0) {
      for (let c = 0; c < 4; c++) outLocal[bone * 4 + c] = world[bone * 4 + c];
      outValid[bone] = 1;
      continue;
    }
    if (sensed[parent] === 1) {
      parentWorld.fromArray(world as unknown as number[], parent * 4);
    } else {
      const grandparent = BONE_PARENT[parent];
      if (grandparent < 0 || sensed[grandparent] !== 1) continue;
      parentWorld.fromArray(world as unknown as number[], grandparent * 4).multiply(meanRotation.fromArray(meanLocal as unknown as number[], parent * 4));
    }
    boneWorld.fromArray(world as unknown as number[], bone * 4);
    parentWorld.invert().multiply(boneWorld).normalize();
    parentWorld.toArray(outLocal as unknown as number[], bone * 4);
    outValid[bone] = 1;
  }
}

/**
 * The rotation the coverage grid of `bone` is measured in: its local rotation, except for the
 * root, whose world rotation loses its heading (coverage of the hips is heading-free).
 * Writes x,y,z,w into out[0..3].
 */
export function coverageRotation(local: Float32Array, bone: number, out: Float32Array | Float64Array): void {
  if (BONE_PARENT[bone] < 0) {
    removeHeading(local, bone * 4, headingOf(local, bone * 4), out, 0);
    return;
  }
  for (let c = 0; c < 4; c++) out[c] = local[bone * 4 + c];
}
