import type { RecordedFrame } from '../../src/recording/recordingTypes';

/** Small accessors for the simulator tests: the single simulated user's joints and truth. */

export function reportedJoint(frame: RecordedFrame, joint: number): number[] {
  const entry = frame.users[0].joints[joint];
  if (entry === null) throw new Error(`frame ${frame.frame}: joint ${joint} is null`);
  return entry;
}

export function truthPosition(frame: RecordedFrame, joint: number): number[] {
  const truth = frame.users[0].truth;
  if (truth === undefined) throw new Error(`frame ${frame.frame}: no truth`);
  return truth.positions[joint];
}

export function corruptOf(frame: RecordedFrame): number[] {
  const truth = frame.users[0].truth;
  if (truth === undefined) throw new Error(`frame ${frame.frame}: no truth`);
  return truth.corrupt;
}

export function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Angle between two unit quaternions (x, y, z, w at `aOffset`/`bOffset`), degrees. */
export function quaternionAngleDegrees(a: ArrayLike<number>, aOffset: number, b: ArrayLike<number>, bOffset: number): number {
  let dot = 0;
  for (let c = 0; c < 4; c++) dot += a[aOffset + c] * b[bOffset + c];
  return (2 * Math.acos(Math.min(1, Math.abs(dot))) * 180) / Math.PI;
}
