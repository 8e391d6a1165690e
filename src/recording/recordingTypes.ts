import type { SensorJointName } from '../skeleton/sensorJoints';

/**
 * In-memory form of skeleton-recording v1 (../../docs/recording.md, the project's copy of the
 * shared spec). These objects are the edge representation used by files, the bridge and the
 * wire; the per-frame synthesis path works on the flat SensorFrame instead.
 */

/** Line 1 of a recording. Unknown extra keys are kept in `extra` and written back as they were. */
export interface RecordingHeader {
  format: 'skeleton-recording';
  version: 1;
  fps: number;
  units: 'mm';
  joints: readonly SensorJointName[];
  source: string;
  extra?: Record<string, unknown>;
}

/**
 * One joint as recorded: [x, y, z, pc, qx, qy, qz, qw, qc] (mm, position confidence in [0, 1],
 * orientation quaternion in sensor space, orientation confidence in [0, 1]), or null when not sent.
 */
export type RecordedJoint = [number, number, number, number, number, number, number, number, number] | null;

export type UserState = 'tracked' | 'calibrating' | 'lost';

/** Ground truth, present only in evaluation recordings. A pipeline never reads it. */
export interface RecordedTruth {
  /** True positions of the 15 joints, mm, sensor space. */
  positions: [number, number, number][];
  /** Indices of joints deliberately corrupted in this frame (beyond ordinary noise). */
  corrupt: number[];
}

export interface RecordedUser {
  id: number;
  state: UserState;
  /** 15 entries, NiTE2 order (SENSOR_JOINTS). */
  joints: RecordedJoint[];
  truth?: RecordedTruth;
}

export interface RecordedFrame {
  /** Milliseconds since the first frame, non-decreasing. */
  t: number;
  /** Integer frame index. */
  frame: number;
  users: RecordedUser[];
}
