import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../skeleton/canonicalSkeleton';
import { posedSensorJoints } from '../../skeleton/restPose';
import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SegmentDatabase } from '../../database/SegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from '../../database/rotationCodec';
import { averageQuaternions } from '../../math/quaternionAverage';
import { bodyCentre } from './bodyMotion';
import { percentile } from '../../math/statistics';

/**
 * What the reliability cues take from the segment database beyond its `limits` and `coverage`
 * blocks, stored in the database by build:segments or computed once per database (construction
 * time, allocates; cached per database):
 *   meanLocal      [B×4]  time-averaged local rotation of the clavicles (identity for the other
 *                         bones): a parent the sensor did not determine this frame (no neck: no
 *                         clavicle) between sensed bones, to turn world rotations into parent frames
 *   jumpLimits     [15]   p99.9 of each sensor joint's displacement in one frame relative to the body
 *                         centre (bodyMotion.ts), metres, canonical proportions, over up to
 *                         JUMP_LIMIT_SAMPLES consecutive frame pairs spread evenly over the database
 */
export interface ReliabilityPriors {
  readonly meanLocal: Float32Array;
  readonly jumpLimits: Float32Array;
}

const cache = new WeakMap<SegmentDatabase, ReliabilityPriors>();

/**
 * The priors of a database: the ones it stores (its PRML and PRJL blocks, written by
 * npm run build:segments), or else computed on first use and cached.
 */
export function reliabilityPriors(database: SegmentDatabase): ReliabilityPriors {
  if (database.meanLocal !== undefined && database.jumpLimits !== undefined) return { meanLocal: database.meanLocal, jumpLimits: database.jumpLimits };
  let priors = cache.get(database);
  if (!priors) {
    priors = computeReliabilityPriors(database);
    cache.set(database, priors);
  }
  return priors;
}

/** The jump limit of a joint: this quantile of its displacement between consecutive frames. */
const JUMP_LIMIT_QUANTILE = 0.999;
/** Frame pairs sampled for the jump limits (evenly over the database; a 1M-frame database stays cheap). */
export const JUMP_LIMIT_SAMPLES = 6000;
/** Bones the sensor may leave out between sensed ones (the clavicles, when the neck is missing). */
const BETWEEN_BONES = [BONE_INDEX.leftShoulder, BONE_INDEX.rightShoulder];

/**
 * The priors computed from the database's frames, whatever it stores (about 0.1 s for the
 * shipped database on a cold start: build:segments stores them so the page need not). Allocates.
 */
export function computeReliabilityPriors(database: SegmentDatabase): ReliabilityPriors {
  const frames = database.frames;
  const meanLocal = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) meanLocal[b * 4 + 3] = 1;
  const one = new Float32Array(frames * 4);
  for (const bone of BETWEEN_BONES) {
    if (frames === 0) break;
    for (let f = 0; f < frames; f++) decodeRotation(database.rotations, (f * BONE_COUNT + bone) * ROTATION_BYTES, one, f * 4);
    averageQuaternions(one, 0, frames, 4, meanLocal, bone * 4);
  }

  // Consecutive frame pairs inside clips, JUMP_LIMIT_SAMPLES of them spread evenly.
  const pairs: number[] = [];
  for (let c = 0; c < database.clips; c++) {
    for (let f = database.clipRanges[c * 2]; f + 1 < database.clipRanges[c * 2 + 1]; f++) pairs.push(f);
  }
  const step = Math.max(1, pairs.length / JUMP_LIMIT_SAMPLES);
  const rotations = new Float32Array(BONE_COUNT * 4);
  const root = new Float32Array(3);
  const joints = [new Float32Array(SENSOR_JOINT_COUNT * 3), new Float32Array(SENSOR_JOINT_COUNT * 3)];
  const centres = [new Float64Array(3), new Float64Array(3)];
  const usable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
  const samples = Math.floor(pairs.length / step);
  const displacements = Array.from({ length: SENSOR_JOINT_COUNT }, () => new Float32Array(samples));
  for (let k = 0; k < samples; k++) {
    const first = pairs[Math.floor(k * step)];
    for (let i = 0; i < 2; i++) {
      const f = first + i;
      for (let b = 0; b < BONE_COUNT; b++) decodeRotation(database.rotations, (f * BONE_COUNT + b) * ROTATION_BYTES, rotations, b * 4);
      for (let axis = 0; axis < 3; axis++) root[axis] = database.rootPositions[f * 3 + axis] / 1000;
      posedSensorJoints(rotations, root, REST_OFFSETS, joints[i]);
      bodyCentre(joints[i], usable, centres[i]);
    }
    const [a, b] = joints;
    const bx = centres[1][0] - centres[0][0];
    const by = centres[1][1] - centres[0][1];
    const bz = centres[1][2] - centres[0][2];
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      displacements[j][k] = Math.hypot(b[j * 3] - a[j * 3] - bx, b[j * 3 + 1] - a[j * 3 + 1] - by, b[j * 3 + 2] - a[j * 3 + 2] - bz);
    }
  }
  const jumpLimits = Float32Array.from(displacements, (list) => percentile(list.sort(), JUMP_LIMIT_QUANTILE) ?? 0);
  return { meanLocal, jumpLimits };
}
