import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../skeleton/canonicalSkeleton';
import { REST_JOINT_POSITIONS } from '../skeleton/restPose';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';
import { headingOf } from '../math/heading';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import type { DatabaseFrames } from './databaseFrames';

/**
 * What the upper body does over time, as motion matching's trajectory features
 * (notes/motion-matching.md), for choosing the segment that fills a body the sensor does not
 * show (privacy mode: only head, neck, shoulders and arms arrive):
 *   0, 1  the neck's horizontal velocity in the body's heading frame (forward, left), m/s;
 *   2     the neck's height over the floor as a fraction of its standing height (1 standing,
 *         about 0.6 seated or crouching).
 * Per segment of the database: the mean over its frames (canonical proportions, the clip's own
 * floor). Each feature is normalised by its spread over the segments (Holden's scheme: every
 * group counts alike whatever its units). The query is the sensed neck over the last
 * WINDOW_SECONDS. Layouts: segment features [S×F], spread [F].
 */
export const FEATURE_COUNT = 3;
/** Span over which the query's neck velocity is measured, seconds (the motion of about one step). */
export const WINDOW_SECONDS = 0.5;
/** Frames of neck history kept (WINDOW_SECONDS at up to 60 fps). */
const HISTORY = 32;

const NECK = BONE_INDEX.neck;

/** Height of the neck joint over the floor in the rest pose, canonical metres. */
export function restNeckHeight(): number {
  return REST_JOINT_POSITIONS[NECK * 3 + 1];
}

/** The segments' trajectory features and their spread (segmentTrajectoryFeatures). */
export interface TrajectoryFeatures {
  readonly features: Float32Array;
  readonly spread: Float32Array;
}

const cache = new WeakMap<SegmentDatabase, TrajectoryFeatures>();

/**
 * Trajectory features of every segment [S×F] and their spread [F] (standard deviation, at least
 * 1e-3), computed once per database (forward kinematics of every frame: 50–80 ms for the shipped
 * one) and shared by every pipeline on it (one per tracked person). Read only.
 */
export function segmentTrajectoryFeatures(frames: DatabaseFrames): TrajectoryFeatures {
  let features = cache.get(frames.database);
  if (!features) {
    features = computeTrajectoryFeatures(frames);
    cache.set(frames.database, features);
  }
  return features;
}

function computeTrajectoryFeatures(frames: DatabaseFrames): TrajectoryFeatures {
  const database = frames.database;
  const count = database.frames;
  const local = new Float32Array(BONE_COUNT * 4);
  const world = new Float32Array(BONE_COUNT * 4);
  const positions = new Float32Array(BONE_COUNT * 3);
  const root = new Float32Array(3);
  const neck = new Float32Array(count * 3);
  const heading = new Float32Array(count);
  // The neck depends on hips…upperChest only (bones are in parents-first order): only those are
  // decoded and placed, a quarter of the whole skeleton's work.
  for (let f = 0; f < count; f++) {
    for (let b = 0; b <= NECK; b++) frames.boneLocal(f, b, local, b * 4);
    frames.root(f, root);
    forwardKinematics(local, root, REST_OFFSETS, positions, world, 0, NECK + 1);
    for (let c = 0; c < 3; c++) neck[f * 3 + c] = positions[NECK * 3 + c];
    heading[f] = headingOf(world, 0);
  }
  const standing = restNeckHeight();
  const segments = database.segmentRanges.length / 3;
  const features = new Float32Array(segments * FEATURE_COUNT);
  for (let s = 0; s < segments; s++) {
    const start = database.segmentRanges[s * 3];
    const stop = database.segmentRanges[s * 3 + 1];
    const clip = database.segmentRanges[s * 3 + 2];
    const clipStart = clip >= 0 ? database.clipRanges[clip * 2] : start;
    const clipStop = clip >= 0 ? database.clipRanges[clip * 2 + 1] : stop;
    let forward = 0;
    let left = 0;
    let height = 0;
    let n = 0;
    for (let f = start; f < stop; f++) {
      const a = Math.max(clipStart, f - 1);
      const b = Math.min(clipStop - 1, f + 1);
      if (b > a) {
        const vx = ((neck[b * 3] - neck[a * 3]) * database.fps) / (b - a);
        const vz = ((neck[b * 3 + 2] - neck[a * 3 + 2]) * database.fps) / (b - a);
        forward += bodyForward(vx, vz, heading[f]);
        left += bodyLeft(vx, vz, heading[f]);
      }
      height += neck[f * 3 + 1] / standing;
      n++;
    }
    features[s * FEATURE_COUNT] = n > 0 ? forward / n : 0;
    features[s * FEATURE_COUNT + 1] = n > 0 ? left / n : 0;
    features[s * FEATURE_COUNT + 2] = n > 0 ? height / n : 1;
  }
  const spread = new Float32Array(FEATURE_COUNT);
  for (let k = 0; k < FEATURE_COUNT; k++) {
    let mean = 0;
    for (let s = 0; s < segments; s++) mean += features[s * FEATURE_COUNT + k];
    mean /= Math.max(1, segments);
    let variance = 0;
    for (let s = 0; s < segments; s++) variance += (features[s * FEATURE_COUNT + k] - mean) ** 2;
    spread[k] = Math.max(1e-3, Math.sqrt(variance / Math.max(1, segments)));
  }
  return { features, spread };
}

/** Forward component (along the heading) of a horizontal velocity; heading 0 faces +z. */
function bodyForward(vx: number, vz: number, heading: number): number {
  return vx * Math.sin(heading) + vz * Math.cos(heading);
}

/** Left component (the body's +x at heading 0) of a horizontal velocity. */
function bodyLeft(vx: number, vz: number, heading: number): number {
  return vx * Math.cos(heading) - vz * Math.sin(heading);
}

/**
 * The query side: the sensed neck over the last WINDOW_SECONDS. `push` once per frame with the
 * neck (canonical metres, the smoothed reliable joint), the body heading, the floor and the
 * person's scale; `features` then gives the query [F] once WINDOW_SECONDS of neck are held.
 * Preallocated; allocates nothing per frame.
 */
export class NeckTrajectory {
  private readonly positions = new Float64Array(HISTORY * 3);
  private readonly times = new Float64Array(HISTORY);
  private count = 0;
  private newest = -1;
  private clock = 0;
  private heading = 0;
  private height = 1;

  reset(): void {
    this.count = 0;
    this.newest = -1;
    this.clock = 0;
  }

  /** Forgets the history (the neck was not reliable). */
  interrupt(): void {
    this.count = 0;
  }

  push(neck: ArrayLike<number>, neckIndex: number, heading: number, floorY: number, scale: number, standingNeckHeight: number, dt: number): void {
    this.clock += dt;
    this.newest = (this.newest + 1) % HISTORY;
    for (let c = 0; c < 3; c++) this.positions[this.newest * 3 + c] = neck[neckIndex + c];
    this.times[this.newest] = this.clock;
    this.count = Math.min(HISTORY, this.count + 1);
    this.heading = heading;
    this.height = (neck[neckIndex + 1] - floorY) / Math.max(1e-3, standingNeckHeight * scale);
  }

  /** Writes the query features into out [F]; false until WINDOW_SECONDS of neck are held. */
  features(out: Float32Array): boolean {
    if (this.count < 2) return false;
    let oldest = this.newest;
    for (let i = 1; i < this.count; i++) {
      const index = (this.newest - i + HISTORY) % HISTORY;
      oldest = index;
      if (this.clock - this.times[index] >= WINDOW_SECONDS) break;
    }
    const span = this.clock - this.times[oldest];
    if (span < WINDOW_SECONDS * 0.9) return false;
    const vx = (this.positions[this.newest * 3] - this.positions[oldest * 3]) / span;
    const vz = (this.positions[this.newest * 3 + 2] - this.positions[oldest * 3 + 2]) / span;
    out[0] = bodyForward(vx, vz, this.heading);
    out[1] = bodyLeft(vx, vz, this.heading);
    out[2] = this.height;
    return true;
  }
}

/**
 * Re-ranks the first `found` candidates (segments [found], their rotation distances [found]) by
 * rotation distance over its mean + `weight` × the squared distance of their trajectory features
 * from `query`, each over its spread; keeps the best `keep` at the front of both arrays
 * (insertion sort: `found` is at most a few dozen) and returns how many are kept. `costs` is
 * scratch of at least `found`. Allocates nothing.
 */
export function rankByTrajectory(
  candidates: Int32Array,
  distances: Float64Array,
  costs: Float64Array,
  found: number,
  keep: number,
  segmentFeatures: Float32Array,
  spread: Float32Array,
  query: Float32Array,
  weight: number,
): number {
  let mean = 0;
  for (let i = 0; i < found; i++) mean += distances[i];
  mean = found > 0 ? mean / found : 1;
  for (let i = 0; i < found; i++) {
    const s = candidates[i];
    let feature = 0;
    for (let f = 0; f < FEATURE_COUNT; f++) feature += ((segmentFeatures[s * FEATURE_COUNT + f] - query[f]) / spread[f]) ** 2;
    costs[i] = (mean > 0 ? distances[i] / mean : 0) + weight * feature;
  }
  for (let i = 1; i < found; i++) {
    const cost = costs[i];
    const segment = candidates[i];
    const distance = distances[i];
    let j = i - 1;
    for (; j >= 0 && costs[j] > cost; j--) {
      costs[j + 1] = costs[j];
      candidates[j + 1] = candidates[j];
      distances[j + 1] = distances[j];
    }
    costs[j + 1] = cost;
    candidates[j + 1] = segment;
    distances[j + 1] = distance;
  }
  return Math.min(found, keep);
}

/** The sensor joint the trajectory follows. */
export const TRAJECTORY_JOINT = SENSOR_INDEX.neck;
