import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { headingOf, removeHeading } from '../math/heading';
import type { CanonicalClip } from './bvhImport';

/**
 * Joint positions of every frame in a body-centred frame: hips at the origin and the hips'
 * heading turned to face +z, so the same gesture done elsewhere in the room, or facing another
 * way, gives the same positions (method.md, section 2.3).
 * Layout: [frames × B × 3] metres. Allocates the result.
 */
export function bodyCentredPositions(clip: CanonicalClip): Float32Array {
  const out = new Float32Array(clip.frames * BONE_COUNT * 3);
  const rotations = new Float32Array(BONE_COUNT * 4);
  const world = new Float32Array(BONE_COUNT * 4);
  const origin = [0, 0, 0];
  const stride = BONE_COUNT * 4;
  for (let f = 0; f < clip.frames; f++) {
    rotations.set(clip.rotations.subarray(f * stride, (f + 1) * stride));
    const heading = headingOf(rotations, BONE_INDEX.hips * 4);
    removeHeading(rotations, BONE_INDEX.hips * 4, heading, rotations, BONE_INDEX.hips * 4);
    forwardKinematics(rotations, origin, REST_OFFSETS, out.subarray(f * BONE_COUNT * 3, (f + 1) * BONE_COUNT * 3), world);
  }
  return out;
}
