import { BONE_COUNT, BONE_PARENT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import type { CanonicalClip } from '../../src/motion/bvhImport';
import { buildSegmentDatabase } from '../../src/database/buildSegmentDatabase';
import type { SegmentDatabaseContent } from '../../src/database/SegmentDatabase';
import type { SegmentationThresholds } from '../../src/motion/segmentation';
import { BLOCK_ENTRY_BYTES, HEADER_BYTES } from '../../src/database/segmentsFormat';
import { axisAngle, multiply } from '../math/quaternionHelpers';
import { sinusoidalClip } from '../motion/canonicalClips';

/** Thresholds for the small test database: short segments, so that it has more than one box. */
export const SMALL_THRESHOLDS: SegmentationThresholds = { gThreshold: 1.5, tThreshold: 30 };

/** Two synthetic clips of sinusoidal joint motion, 100 and 120 frames at 30 fps. */
export function smallClips(): CanonicalClip[] {
  return [sinusoidalClip('swing_a', 100, 1), sinusoidalClip('swing_b', 120, 2)];
}

/** The segment database built from smallClips(). */
export function smallContent(): SegmentDatabaseContent {
  return buildSegmentDatabase(smallClips(), SMALL_THRESHOLDS);
}

/**
 * Body-space rotations [frames × B × 4] of a clip, computed here without the project's FK or
 * heading code: world rotations by composing local rotations down the parent map, then the
 * hips' yaw (the heading of its forward axis +z) taken off every bone.
 */
export function bodySpaceRotations(clip: CanonicalClip): Float64Array {
  const out = new Float64Array(clip.frames * BONE_COUNT * 4);
  const world: number[][] = [];
  for (let f = 0; f < clip.frames; f++) {
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const local = clip.rotations.subarray((f * BONE_COUNT + bone) * 4, (f * BONE_COUNT + bone) * 4 + 4);
      world[bone] = BONE_PARENT[bone] < 0 ? [...local] : multiply(world[BONE_PARENT[bone]], local);
    }
    const [x, y, z, w] = world[BONE_INDEX.hips];
    const heading = Math.atan2(2 * (x * z + w * y), 1 - 2 * (x * x + y * y));
    const unturn = axisAngle([0, 1, 0], -heading);
    for (let bone = 0; bone < BONE_COUNT; bone++) out.set(multiply(unturn, world[bone]), (f * BONE_COUNT + bone) * 4);
  }
  return out;
}

/** Byte offset of the block table entry with this tag (the test fails if there is none). */
export function blockEntry(bytes: Uint8Array, tag: string): number {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const count = view.getUint32(16, true);
  for (let i = 0; i < count; i++) {
    const at = HEADER_BYTES + i * BLOCK_ENTRY_BYTES;
    if (String.fromCharCode(...bytes.subarray(at, at + 4)) === tag) return at;
  }
  throw new Error(`no ${tag} entry in the block table`);
}
