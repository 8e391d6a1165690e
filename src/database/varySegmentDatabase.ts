import { BONE_COUNT, BONE_INDEX, BONE_MIRROR } from '../skeleton/canonicalSkeleton';
import { multiplyQuaternionsFlat } from '../math/quaternionLog';
import type { CanonicalClip } from '../motion/bvhImport';
import { resampleMotion } from '../motion/resampleMotion';
import type { SegmentationThresholds } from '../motion/segmentation';
import { createRng, type Rng } from '../math/rng';
import { buildSegmentDatabase } from './buildSegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from './rotationCodec';
import type { SegmentDatabaseContent } from './SegmentDatabase';

/** Slowest and fastest time warp of a copy (playback speed relative to the source clip). */
export const WARP_RANGE: readonly [number, number] = [0.8, 1.25];
/** Largest constant rotation offset added to each bone of a copy, radians (4°). */
export const MAX_BONE_OFFSET = (4 * Math.PI) / 180;

/** How one copy of a clip was varied (for tests and logs). */
export interface ClipVariation {
  /** Index of the source clip. */
  clip: number;
  /** Left and right swapped (the mirror x → −x). */
  mirrored: boolean;
  /** Playback speed: the copy has about frames / warp frames. */
  warp: number;
  /** Turn about +y of the whole clip, radians. */
  heading: number;
  /** [B×4] constant local rotation offset per bone, x, y, z, w (applied after the clip's own). */
  offsets: Float32Array;
}

export interface VariedDatabase {
  content: SegmentDatabaseContent;
  /** One entry per clip of `content`, in its clip order. */
  variations: ClipVariation[];
}

/**
 * A synthetic database of `targetFrames` frames in which no two segments are the same, for
 * benchmarks of how the search cost grows with real data (a database of whole copies,
 * tileSegmentDatabase, lets the k-d tree put every copy of a segment in one leaf). The clips of
 * `content` are decoded and copied over and over; each copy is mirrored or not, time-warped by
 * a factor in WARP_RANGE (rotations resampled by slerp, resampleMotion), turned to a random
 * heading, and each bone gets a constant rotation offset of up to MAX_BONE_OFFSET. The last
 * copy is cut short so that the total is exactly `targetFrames`. The copies are then built
 * into a database by buildSegmentDatabase with `content`'s thresholds: segmentation, means,
 * boxes, limits, coverage and contacts are made exactly as the real build makes them.
 * Deterministic for the same content, size and seed; allocates freely (tool path).
 */
export function varySegmentDatabase(content: SegmentDatabaseContent, targetFrames: number, seed = 1): VariedDatabase {
  if (!(Number.isInteger(targetFrames) && targetFrames > 0)) throw new RangeError(`a varied database needs a whole number of frames > 0 (got ${targetFrames})`);
  const sources = clipsOfDatabase(content);
  const rng = createRng(seed);
  const clips: CanonicalClip[] = [];
  const variations: ClipVariation[] = [];
  let total = 0;
  for (let copy = 0; total < targetFrames; copy++) {
    for (let c = 0; c < sources.length && total < targetFrames; c++) {
      const variation = randomVariation(rng, c);
      let varied = varyClip(sources[c], variation, `${sources[c].name}~${copy}`);
      if (total + varied.frames > targetFrames) varied = cutClip(varied, targetFrames - total);
      clips.push(varied);
      variations.push(variation);
      total += varied.frames;
    }
  }
  const thresholds: SegmentationThresholds = { ...content.meta.thresholds };
  return { content: buildSegmentDatabase(clips, thresholds), variations };
}

/**
 * The clips of a database as canonical clips (decoded rotations; root positions in metres,
 * x and z relative to each clip's first frame, as stored). Allocates.
 */
export function clipsOfDatabase(content: SegmentDatabaseContent): CanonicalClip[] {
  const clips: CanonicalClip[] = [];
  const stride = BONE_COUNT * 4;
  for (let c = 0; c < content.clipRanges.length / 2; c++) {
    const start = content.clipRanges[c * 2];
    const frames = content.clipRanges[c * 2 + 1] - start;
    const rotations = new Float32Array(frames * stride);
    const rootPositions = new Float32Array(frames * 3);
    for (let i = 0; i < frames * BONE_COUNT; i++) decodeRotation(content.rotations, (start * BONE_COUNT + i) * ROTATION_BYTES, rotations, i * 4);
    for (let i = 0; i < frames * 3; i++) rootPositions[i] = content.rootPositions[start * 3 + i] / 1000;
    clips.push({ name: content.meta.clips[c], fps: content.meta.fps, frames, rootPositions, rotations });
  }
  return clips;
}

/** Draws one copy's variation of source clip `clip`. */
function randomVariation(rng: Rng, clip: number): ClipVariation {
  const mirrored = rng.next() < 0.5;
  // Log-uniform, so that slowing down and speeding up are equally likely.
  const warp = Math.exp(rng.uniform(Math.log(WARP_RANGE[0]), Math.log(WARP_RANGE[1])));
  const heading = rng.uniform(-Math.PI, Math.PI);
  const offsets = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) {
    // A uniformly random axis (normalised Gaussian) and an angle up to MAX_BONE_OFFSET.
    const x = rng.gaussian(), y = rng.gaussian(), z = rng.gaussian();
    const norm = Math.hypot(x, y, z) || 1;
    const half = rng.uniform(0, MAX_BONE_OFFSET) / 2;
    const s = Math.sin(half) / norm;
    offsets.set([x * s, y * s, z * s, Math.cos(half)], b * 4);
  }
  return { clip, mirrored, warp, heading, offsets };
}

/**
 * One varied copy of a clip. The mirror x → −x maps a rotation (x, y, z, w) to (x, −y, −z, w)
 * and swaps left and right bones (BONE_MIRROR; the rest skeleton is symmetric, so joint positions
 * mirror exactly); the heading turns the hips' rotation and the root path about +y.
 */
export function varyClip(clip: CanonicalClip, variation: ClipVariation, name: string): CanonicalClip {
  // Playing the clip `warp` times faster is resampling it as if it had been recorded at fps · warp.
  const warped = resampleMotion({ ...clip, fps: clip.fps * variation.warp }, clip.fps);
  const frames = warped.frames;
  const stride = BONE_COUNT * 4;
  const rotations = new Float32Array(frames * stride);
  const rootPositions = new Float32Array(frames * 3);
  const hips = BONE_INDEX.hips * 4;
  const turn = [0, Math.sin(variation.heading / 2), 0, Math.cos(variation.heading / 2)];
  const cos = Math.cos(variation.heading);
  const sin = Math.sin(variation.heading);
  for (let f = 0; f < frames; f++) {
    for (let b = 0; b < BONE_COUNT; b++) {
      const from = f * stride + (variation.mirrored ? BONE_MIRROR[b] : b) * 4;
      const to = f * stride + b * 4;
      const sign = variation.mirrored ? -1 : 1;
      rotations[to] = warped.rotations[from];
      rotations[to + 1] = sign * warped.rotations[from + 1];
      rotations[to + 2] = sign * warped.rotations[from + 2];
      rotations[to + 3] = warped.rotations[from + 3];
      multiplyQuaternionsFlat(rotations, to, variation.offsets, b * 4, rotations, to);
    }
    multiplyQuaternionsFlat(turn, 0, rotations, f * stride + hips, rotations, f * stride + hips);
    const x = (variation.mirrored ? -1 : 1) * warped.rootPositions[f * 3];
    const z = warped.rootPositions[f * 3 + 2];
    // Ry(h) applied to (x, 0, z).
    rootPositions[f * 3] = cos * x + sin * z;
    rootPositions[f * 3 + 1] = warped.rootPositions[f * 3 + 1];
    rootPositions[f * 3 + 2] = -sin * x + cos * z;
  }
  return { name, fps: clip.fps, frames, rootPositions, rotations };
}

/** The first `frames` frames of a clip (views, no copy). */
function cutClip(clip: CanonicalClip, frames: number): CanonicalClip {
  return { ...clip, frames, rootPositions: clip.rootPositions.subarray(0, frames * 3), rotations: clip.rotations.subarray(0, frames * BONE_COUNT * 4) };
}
