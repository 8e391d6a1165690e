import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';

/**
 * The working buffers of one simulated frame, reused for every frame (the failure functions
 * allocate nothing). Layouts: positions [15×3] mm sensor space, orientations [15×4] x,y,z,w,
 * confidences [15], NiTE2 joint order.
 *
 * `truth` is the exact pose, `nominal*` the pose with ordinary noise (what a working tracker
 * reports), `positions`/`orientations`/`pc`/`qc` what is finally reported after the failures.
 * `previous*` are the values reported in the previous frame (the nominal pose on frame 0).
 */
export interface SensorFrameState {
  /** Index of the frame in the simulated window. */
  frame: number;
  readonly fps: number;
  readonly truth: Float64Array;
  readonly nominalPositions: Float64Array;
  readonly nominalOrientations: Float64Array;
  readonly positions: Float64Array;
  readonly orientations: Float64Array;
  readonly pc: Float64Array;
  readonly qc: Float64Array;
  /** 1 for joints whose position a failure moved; their own orientation is re-derived afterwards. */
  readonly moved: Uint8Array;
  readonly previousPositions: Float64Array;
  readonly previousOrientations: Float64Array;
}

/** Allocates the buffers (once per simulation). */
export function createSensorFrameState(fps: number): SensorFrameState {
  return {
    frame: 0,
    fps,
    truth: new Float64Array(SENSOR_JOINT_COUNT * 3),
    nominalPositions: new Float64Array(SENSOR_JOINT_COUNT * 3),
    nominalOrientations: new Float64Array(SENSOR_JOINT_COUNT * 4),
    positions: new Float64Array(SENSOR_JOINT_COUNT * 3),
    orientations: new Float64Array(SENSOR_JOINT_COUNT * 4),
    pc: new Float64Array(SENSOR_JOINT_COUNT),
    qc: new Float64Array(SENSOR_JOINT_COUNT),
    moved: new Uint8Array(SENSOR_JOINT_COUNT),
    previousPositions: new Float64Array(SENSOR_JOINT_COUNT * 3),
    previousOrientations: new Float64Array(SENSOR_JOINT_COUNT * 4),
  };
}

/**
 * Reports joint j at the (noise-free) target position x, y, z (mm) plus the joint's own noise of
 * this frame, so a corrupted joint jitters like any other; marks it as moved.
 */
export function moveJointTo(state: SensorFrameState, joint: number, x: number, y: number, z: number): void {
  const p = joint * 3;
  state.positions[p] = x + state.nominalPositions[p] - state.truth[p];
  state.positions[p + 1] = y + state.nominalPositions[p + 1] - state.truth[p + 1];
  state.positions[p + 2] = z + state.nominalPositions[p + 2] - state.truth[p + 2];
  state.moved[joint] = 1;
}

/**
 * The body's axes from the true hips, sensor space, unit vectors: `left` points from the right
 * hip to the left hip, `forward` is where the person faces (−z when facing the sensor), up is +y.
 * Writes left into out[0..2] and forward into out[3..5].
 */
export function bodyAxes(truth: Float64Array, out: Float64Array): void {
  const l = SENSOR_INDEX.leftHip * 3;
  const r = SENSOR_INDEX.rightHip * 3;
  // Level the hip line so that a tilted pelvis does not tilt "forward".
  let lx = truth[l] - truth[r];
  let lz = truth[l + 2] - truth[r + 2];
  const length = Math.hypot(lx, lz) || 1;
  lx /= length;
  lz /= length;
  out[0] = lx;
  out[1] = 0;
  out[2] = lz;
  // forward = up × left = (0,1,0) × (lx,0,lz) = (lz, 0, −lx).
  out[3] = lz;
  out[4] = 0;
  out[5] = -lx;
}

/** Episode ramp: 1/3, 2/3, 1, …, 1, 2/3, 1/3 over `frames` frames, so failures slide in and out. */
export function rampWeight(index: number, frames: number, rampFrames = 3): number {
  return Math.min(1, (index + 1) / rampFrames, (frames - index) / rampFrames);
}
