import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import type { CanonicalClip } from './bvhImport';

/** Height of the toe joints above the floor when standing flat in the rest pose, metres. */
export const REST_TOE_HEIGHT =
  REST_ROOT_POSITION[1] +
  [BONE_INDEX.leftUpperLeg, BONE_INDEX.leftLowerLeg, BONE_INDEX.leftFoot, BONE_INDEX.leftToes].reduce((sum, bone) => sum + REST_OFFSETS[bone * 3 + 1], 0);

/**
 * Shifts a clip vertically so that its lowest toe over the whole clip is at REST_TOE_HEIGHT:
 * mocap floors differ per session, the canonical floor is y = 0. Modifies the clip in place.
 */
export function alignClipToFloor(clip: CanonicalClip): void {
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  let lowest = Infinity;
  for (let f = 0; f < clip.frames; f++) {
    forwardKinematics(clip.rotations, clip.rootPositions.subarray(f * 3, f * 3 + 3), REST_OFFSETS, positions, world, f * BONE_COUNT * 4);
    lowest = Math.min(lowest, positions[BONE_INDEX.leftToes * 3 + 1], positions[BONE_INDEX.rightToes * 3 + 1]);
  }
  const shift = REST_TOE_HEIGHT - lowest;
  for (let f = 0; f < clip.frames; f++) clip.rootPositions[f * 3 + 1] += shift;
}
