import type { RecordedFrame, RecordedJoint, RecordedTruth, RecordedUser, RecordingHeader } from './recordingTypes';

/**
 * Writing skeleton-recording v1 lines. Output is compact and deterministic: keys in the spec's
 * order, no spaces, numbers rounded to a fixed number of decimals (below). Rounding is
 * idempotent, so reading a written file and writing it again gives the same bytes. Pure.
 */

/** Positions (joint and truth) are kept to 0.1 mm: finer than any depth sensor resolves. */
export const POSITION_DECIMALS = 1;
/** Confidences pc and qc: 0.001 (NiTE2 itself reports 0, 0.5 or 1). */
export const CONFIDENCE_DECIMALS = 3;
/** Quaternion components: 1e-4, an angular error below 0.02°. */
export const QUATERNION_DECIMALS = 4;
/** Frame time `t`: 0.001 ms. */
export const TIME_DECIMALS = 3;

const POSITION_SCALE = 10 ** POSITION_DECIMALS;
const CONFIDENCE_SCALE = 10 ** CONFIDENCE_DECIMALS;
const QUATERNION_SCALE = 10 ** QUATERNION_DECIMALS;
const TIME_SCALE = 10 ** TIME_DECIMALS;

/** Rounds to 1/scale; numbers too large to scale (|x| ≳ 1e305) are already integral and kept. */
function round(value: number, scale: number): number {
  const rounded = Math.round(value * scale) / scale;
  // -0 prints as 0 anyway; the guard keeps huge values finite instead of turning them to Infinity.
  return Number.isFinite(rounded) ? rounded : value;
}

/** Rounds a frame time the way the writer does (ms, TIME_DECIMALS). */
export function roundTime(t: number): number {
  return round(t, TIME_SCALE);
}

function roundJoint(joint: RecordedJoint): RecordedJoint {
  if (joint === null) return null;
  return [
    round(joint[0], POSITION_SCALE),
    round(joint[1], POSITION_SCALE),
    round(joint[2], POSITION_SCALE),
    round(joint[3], CONFIDENCE_SCALE),
    round(joint[4], QUATERNION_SCALE),
    round(joint[5], QUATERNION_SCALE),
    round(joint[6], QUATERNION_SCALE),
    round(joint[7], QUATERNION_SCALE),
    round(joint[8], CONFIDENCE_SCALE),
  ];
}

function roundTruth(truth: RecordedTruth): RecordedTruth {
  return {
    positions: truth.positions.map((p) => [round(p[0], POSITION_SCALE), round(p[1], POSITION_SCALE), round(p[2], POSITION_SCALE)]),
    corrupt: truth.corrupt.slice(),
  };
}

export interface FormatFrameOptions {
  /** Keep `truth` (evaluation recordings). The wire never carries it. Default true. */
  includeTruth?: boolean;
}

/** The frame as the plain object that is written: rounded, keys in spec order. Allocates. */
export function toWrittenFrame(frame: RecordedFrame, options: FormatFrameOptions = {}): RecordedFrame {
  const includeTruth = options.includeTruth ?? true;
  return {
    t: roundTime(frame.t),
    frame: frame.frame,
    users: frame.users.map((user): RecordedUser => {
      const written: RecordedUser = { id: user.id, state: user.state, joints: user.joints.map(roundJoint) };
      if (includeTruth && user.truth !== undefined) written.truth = roundTruth(user.truth);
      return written;
    }),
  };
}

/** One frame line, without the trailing newline. Does not validate: see RecordingFileWriter. */
export function formatFrameLine(frame: RecordedFrame, options: FormatFrameOptions = {}): string {
  return JSON.stringify(toWrittenFrame(frame, options));
}

/** The header line, without the trailing newline. Extra keys follow the spec's keys. */
export function formatHeaderLine(header: RecordingHeader): string {
  const written: Record<string, unknown> = {
    format: header.format,
    version: header.version,
    fps: header.fps,
    units: header.units,
    joints: header.joints,
    source: header.source,
  };
  for (const [key, value] of Object.entries(header.extra ?? {})) {
    // Own keys only, and defined rather than assigned: an extra key named "constructor" or
    // "toString" is not a spec key, and one named "__proto__" must stay a key, not set a prototype.
    if (!Object.hasOwn(written, key)) Object.defineProperty(written, key, { value, enumerable: true, writable: true, configurable: true });
  }
  return JSON.stringify(written);
}
