import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import type { RecordedUser } from '../recording/recordingTypes';

/**
 * One sensor frame as flat arrays (the per-frame path uses this, never the JSON objects).
 * Layout (J = 15 sensor joints, NiTE2 order):
 *   positions               Float32Array [J×3] mm, sensor space
 *   confidences             Float32Array [J]   position confidence in [0, 1]; −1 when the joint is null (not sent)
 *   orientations            Float32Array [J×4] x,y,z,w, sensor space (identity when null)
 *   orientationConfidences  Float32Array [J]   in [0, 1]; 0 when null
 */
export interface SensorFrame {
  positions: Float32Array;
  confidences: Float32Array;
  orientations: Float32Array;
  orientationConfidences: Float32Array;
}

/** Allocates an empty sensor frame (every joint null). */
export function createSensorFrame(): SensorFrame {
  const frame = {
    positions: new Float32Array(SENSOR_JOINT_COUNT * 3),
    confidences: new Float32Array(SENSOR_JOINT_COUNT),
    orientations: new Float32Array(SENSOR_JOINT_COUNT * 4),
    orientationConfidences: new Float32Array(SENSOR_JOINT_COUNT),
  };
  clearSensorFrame(frame);
  return frame;
}

/** Marks every joint null. */
export function clearSensorFrame(frame: SensorFrame): void {
  frame.positions.fill(0);
  frame.confidences.fill(-1);
  frame.orientations.fill(0);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) frame.orientations[j * 4 + 3] = 1;
  frame.orientationConfidences.fill(0);
}

/**
 * Copies a recorded user's joints into a flat frame (no allocation). `truth` is never read.
 * A user that is not "tracked" gives a frame of null joints.
 */
export function sensorFrameFromUser(user: RecordedUser | null, out: SensorFrame): void {
  clearSensorFrame(out);
  if (!user || user.state !== 'tracked') return;
  const joints = user.joints;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const joint = joints[j];
    if (!joint) continue;
    out.positions[j * 3] = joint[0];
    out.positions[j * 3 + 1] = joint[1];
    out.positions[j * 3 + 2] = joint[2];
    out.confidences[j] = joint[3];
    out.orientations[j * 4] = joint[4];
    out.orientations[j * 4 + 1] = joint[5];
    out.orientations[j * 4 + 2] = joint[6];
    out.orientations[j * 4 + 3] = joint[7];
    out.orientationConfidences[j] = joint[8];
  }
}

/** A joint whose position can be used at all: present and not "not tracked" (pc > 0). */
export function jointUsable(frame: SensorFrame, joint: number): boolean {
  return frame.confidences[joint] > 0;
}
