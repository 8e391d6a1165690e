import { BONE_COUNT, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics, sensorJointPositions } from '../../src/skeleton/forwardKinematics';
import { REST_ROTATIONS } from '../../src/skeleton/restPose';
import { canonicalToSensorPosition } from '../../src/skeleton/sensorSpace';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { buildSegmentDatabase } from '../../src/database/buildSegmentDatabase';
import { writeSegmentDatabase } from '../../src/database/writeSegmentDatabase';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import type { SegmentDatabase } from '../../src/database/SegmentDatabase';
import type { CanonicalClip } from '../../src/motion/bvhImport';
import { createSensorFrame, type SensorFrame } from '../../src/synthesis/sensorFrame';
import { smallClips, SMALL_THRESHOLDS } from '../database/smallDatabase';

/** The canonical skeleton as a filler's proportions. */
export const CANONICAL_PROPORTIONS = Object.freeze({ offsets: REST_OFFSETS, scale: 1 });
/** Every sensor joint reliable. */
export const ALL_RELIABLE: Uint8Array = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);

/** A fresh copy of the rest pose's local rotations [B×4]. */
export function restPose(): Float32Array {
  return REST_ROTATIONS.slice();
}

/** A database written and read back from clips made in code. */
export function databaseFrom(clips: CanonicalClip[], thresholds = SMALL_THRESHOLDS): SegmentDatabase {
  return readSegmentDatabase(writeSegmentDatabase(buildSegmentDatabase(clips, thresholds)));
}

/** The small two-clip database of the database tests. */
export function smallDatabase(): SegmentDatabase {
  return databaseFrom(smallClips());
}

/**
 * The sensor frame a perfect sensor would report for a canonical pose (all joints pc = 1,
 * no orientations), placed `distance` metres in front of the sensor.
 */
export function sensorFrameOfPose(rotations: Float32Array, root: ArrayLike<number>, rotationOffset = 0, present?: Uint8Array): SensorFrame {
  const joints = sensorJointsOfPose(rotations, root, REST_OFFSETS, rotationOffset);
  const frame = createSensorFrame();
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    if (present && !present[j]) continue;
    canonicalToSensorPosition(joints, j * 3, frame.positions, j * 3);
    frame.confidences[j] = 1;
  }
  return frame;
}

/** True sensor-joint positions (canonical metres) of a canonical pose. */
export function sensorJointsOfPose(rotations: Float32Array, root: ArrayLike<number>, offsets: Float32Array = REST_OFFSETS, rotationOffset = 0, siteScale = 1): Float32Array {
  const positions = new Float32Array(BONE_COUNT * 3);
  const world = new Float32Array(BONE_COUNT * 4);
  const joints = new Float32Array(SENSOR_JOINT_COUNT * 3);
  forwardKinematics(rotations, root, offsets, positions, world, rotationOffset);
  sensorJointPositions(positions, world, joints, siteScale);
  return joints;
}
