import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import type { CanonicalClip } from '../motion/bvhImport';
import { decodeRotation, ROTATION_BYTES } from './rotationCodec';
import type { SegmentDatabase } from './SegmentDatabase';

/** Largest angle (degrees) between a clip rotation and its stored, packed value. */
export function measureQuantisationError(clips: readonly CanonicalClip[], database: SegmentDatabase): number {
  const decoded = new Float32Array(4);
  let worst = 0;
  clips.forEach((clip, c) => {
    const base = database.clipRanges[c * 2];
    for (let i = 0; i < clip.frames * BONE_COUNT; i++) {
      decodeRotation(database.rotations, (base * BONE_COUNT + i) * ROTATION_BYTES, decoded, 0);
      const dot = Math.abs(decoded[0] * clip.rotations[i * 4] + decoded[1] * clip.rotations[i * 4 + 1] + decoded[2] * clip.rotations[i * 4 + 2] + decoded[3] * clip.rotations[i * 4 + 3]);
      worst = Math.max(worst, 2 * Math.acos(Math.min(1, dot)));
    }
  });
  return (worst * 180) / Math.PI;
}
