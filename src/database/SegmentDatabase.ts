import type { SegmentDatabaseMeta } from './segmentsFormat';

/**
 * The segment database as parallel flat arrays (one struct, frames × bones), shared by the
 * builder (which fills it) and the reader (whose arrays are views into the loaded buffer).
 *
 * Layouts (B = BONE_COUNT, ROTATION_BYTES = 5):
 *   rotations      Uint8Array  [frames × B × 5]  local rotations, packed (rotationCodec.ts); the hips' is its world rotation
 *   rootPositions  Int16Array  [frames × 3]      hips position, mm: x, z relative to the clip's first frame, y above the floor
 *   contacts       Uint8Array  [frames]          bit 0: left foot planted, bit 1: right foot planted
 *   clipRanges     Int32Array  [clips × 2]       half-open frame range of each clip
 *   segmentRanges  Int32Array  [segments × 3]    start, stop (half-open, inside one clip), clip index
 *   segmentMeans   Uint8Array  [segments × B × 5] time-averaged body-space rotation of each bone (heading removed), packed
 *   limits         Float32Array [B × 4]          p99.9 angular speed (rad/s), p99.9 angular acceleration (rad/s²), max speed, max acceleration of the local rotation
 *   coverage       Uint8Array  [B × 256]         16×16 octahedral grid of each bone's direction in its parent's frame: frames seen, saturating at 255
 *   meanLocal      Float32Array [B × 4]         optional, with jumpLimits: the reliability priors (reliabilityPriors.ts) stored by
 *   jumpLimits     Float32Array [15]            npm run build:segments, so a page need not compute them; absent, they are computed at load
 */
export interface SegmentDatabaseContent {
  meta: SegmentDatabaseMeta;
  rotations: Uint8Array;
  rootPositions: Int16Array;
  contacts: Uint8Array;
  clipRanges: Int32Array;
  segmentRanges: Int32Array;
  segmentMeans: Uint8Array;
  limits: Float32Array;
  coverage: Uint8Array;
  meanLocal?: Float32Array;
  jumpLimits?: Float32Array;
}

/** A loaded database: the content plus its counts. */
export interface SegmentDatabase extends SegmentDatabaseContent {
  frames: number;
  segments: number;
  clips: number;
  fps: number;
}
