import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../skeleton/forwardKinematics';
import { SENSOR_JOINT_COUNT } from '../../skeleton/sensorJoints';
import type { SegmentDatabase } from '../../database/SegmentDatabase';
import { decodeRotation, ROTATION_BYTES } from '../../database/rotationCodec';
import { averageQuaternions } from '../../math/quaternionAverage';
import { bodyCentre } from './bodyMotion';

/**
 * What the reliability cues take from the segment database beyond its `limits` and `coverage`
 * blocks, computed once per database (construction time, allocates; cached per database):
 *   meanLocal      [B×4]  time-averaged local rotation of each bone; used for bones the sensor never
 *                         determines that sit between sensed ones (the shoulders, whose CMU clavicle
 *                         barely moves), to turn world rotations into parent frames
 *   jumpLimits     [15]   p99.9 over the database of each sensor joint's displacement in one frame
 *                         relative to the body centre (bodyMotion.ts), metres, canonical proportions
 */
export interface ReliabilityPriors {
  readonly meanLocal: Float32Array;
  readonly jumpLimits: Float32Array;
}

const cache = new WeakMap<SegmentDatabase, ReliabilityPriors>();

/** The priors of a database (computed on first use, then cached). */
export function reliabilityPriors(database: SegmentDatabase): ReliabilityPriors {
  let priors = cache.get(database);
  if (!priors) {
    priors = computePriors(database);
    cache.set(database, priors);
  }
  return priors;
}

/** Quantile of a sorted copy. */
function quantile(values: Float32Array, p: number): number {
  if (values.length === 0) return 0;
  const sorted = Float32Array.from(values).sort();
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

function computePriors(database: SegmentDatabase): ReliabilityPriors {
  const frames = database.frames;
  const decoded = new Float32Array(frames * BONE_COUNT * 4);
  for (let f = 0; f < frames; f++) {
    for (let b = 0; b < BONE_COUNT; b++) decodeRotation(database.rotations, (f * BONE_COUNT + b) * ROTATION_BYTES, decoded, (f * BONE_COUNT + b) * 4);
  }
  const meanLocal = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) {
    if (frames === 0) {
      meanLocal[b * 4 + 3] = 1;
      continue;
    }
    averageQuaternions(decoded, b * 4, frames, BONE_COUNT * 4, meanLocal, b * 4);
  }
  // The root's mean world rotation is meaningless (heading); keep identity.
  meanLocal.fill(0, BONE_INDEX.hips * 4, BONE_INDEX.hips * 4 + 3);
  meanLocal[BONE_INDEX.hips * 4 + 3] = 1;

  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const root = new Float32Array(3);
  const current = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const previous = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const usable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
  const centre = new Float64Array(3);
  const previousCentre = new Float64Array(3);
  const displacements: number[][] = Array.from({ length: SENSOR_JOINT_COUNT }, () => []);
  for (let c = 0; c < database.clips; c++) {
    const start = database.clipRanges[c * 2];
    const stop = database.clipRanges[c * 2 + 1];
    for (let f = start; f < stop; f++) {
      for (let axis = 0; axis < 3; axis++) root[axis] = database.rootPositions[f * 3 + axis] / 1000;
      forwardKinematics(decoded, root, REST_OFFSETS, positions, world, f * BONE_COUNT * 4);
      sensorJointPositions(positions, world, current);
      bodyCentre(current, usable, centre);
      if (f > start) {
        const bx = centre[0] - previousCentre[0];
        const by = centre[1] - previousCentre[1];
        const bz = centre[2] - previousCentre[2];
        for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
          displacements[j].push(Math.hypot(current[j * 3] - previous[j * 3] - bx, current[j * 3 + 1] - previous[j * 3 + 1] - by, current[j * 3 + 2] - previous[j * 3 + 2] - bz));
        }
      }
      previous.set(current);
      previousCentre.set(centre);
    }
  }
  const jumpLimits = Float32Array.from(displacements, (list) => quantile(Float32Array.from(list), 0.999));
  return { meanLocal, jumpLimits };
}
