import { BONE_COUNT, BONE_INDEX, REST_OFFSETS, REST_ROOT_POSITION } from '../skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../skeleton/forwardKinematics';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { headingOf, rotateFloorVector } from '../math/heading';
import { DatabaseFrames } from '../synthesis/databaseFrames';

/** A database frame counts as standing when its hips are at least this fraction of the rest hips height… */
export const STANDING_HIPS_FRACTION = 0.9;
/** …and its root moves slower than this over the floor, m/s. */
export const STANDING_ROOT_SPEED = 0.2;
/** Every how many database frames are read (the mean changes by well under 1 mm at 1). */
const STANDING_STRIDE = 4;

const ORIGIN: readonly number[] = [0, 0, 0];

/**
 * The database's mean standing pose: the 15 sensor joints averaged over the standing frames of the
 * segment database (hips ≥ STANDING_HIPS_FRACTION of the rest height, root slower than
 * STANDING_ROOT_SPEED over the floor), each relative to the midpoint of the two shoulder sites,
 * in the body's frame (hips heading removed: facing +z), canonical proportions, metres.
 * Layout [15×3]. Falls back to every frame when none stands (a tiny test database). Allocates
 * (load time).
 */
export function databaseStandingPose(database: SegmentDatabase): Float32Array {
  const frames = new DatabaseFrames(database);
  const local = new Float32Array(BONE_COUNT * 4);
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const floor = new Float32Array(2);
  const root = new Float32Array(6);
  const sum = new Float64Array(SENSOR_JOINT_COUNT * 3);
  const everySum = new Float64Array(SENSOR_JOINT_COUNT * 3);
  let count = 0;
  let everyCount = 0;
  const clips = database.clipRanges;
  const L = SENSOR_INDEX.leftShoulder * 3;
  const R = SENSOR_INDEX.rightShoulder * 3;
  for (let c = 0; c < clips.length / 2; c++) {
    for (let f = clips[c * 2] + 1; f < clips[c * 2 + 1]; f += STANDING_STRIDE) {
      frames.root(f, root, 0);
      frames.root(f - 1, root, 3);
      const speed = Math.hypot(root[0] - root[3], root[2] - root[5]) * database.fps;
      frames.local(f, local);
      forwardKinematics(local, ORIGIN, REST_OFFSETS, positions, world);
      sensorJointPositions(positions, world, joints);
      const heading = headingOf(local, BONE_INDEX.hips * 4);
      const standing = root[1] >= STANDING_HIPS_FRACTION * REST_ROOT_POSITION[1] && speed < STANDING_ROOT_SPEED;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const o = j * 3;
        const x = joints[o] - (joints[L] + joints[R]) / 2;
        const y = joints[o + 1] - (joints[L + 1] + joints[R + 1]) / 2;
        const z = joints[o + 2] - (joints[L + 2] + joints[R + 2]) / 2;
        rotateFloorVector(x, z, heading, floor, 0);
        everySum[o] += floor[0];
        everySum[o + 1] += y;
        everySum[o + 2] += floor[1];
        if (!standing) continue;
        sum[o] += floor[0];
        sum[o + 1] += y;
        sum[o + 2] += floor[1];
      }
      everyCount++;
      if (standing) count++;
    }
  }
  const pose = new Float32Array(SENSOR_JOINT_COUNT * 3);
  const [from, n] = count > 0 ? [sum, count] : [everySum, everyCount];
  for (let i = 0; i < pose.length; i++) pose[i] = n > 0 ? from[i] / n : 0;
  return pose;
}
