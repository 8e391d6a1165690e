import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { SENSOR_ORIENTATION_BONE } from '../skeleton/sensorMapping';
import type { Rng } from '../math/rng';

/**
 * Ordinary depth-sensor jitter: what every Kinect-class skeleton shows even when the tracker
 * is right. Not a failure, never listed in truth.corrupt.
 *
 * Position noise per joint and axis is Gaussian with a standard deviation that grows with the
 * square of the depth z (structured-light disparity error): σ_xy(z) = a + b·z² millimetres with
 * z in metres (3.0 mm at 1.5 m, 9.9 mm at 2.5 m, 15.0 mm at 3.5 m), and the depth axis is
 * noisier, σ_z = depthFactor·σ_xy. Each joint has a factor (hands and feet jitter most).
 * The noise is correlated in time: a unit-variance AR(1) process per joint and axis with a
 * time constant of correlationSeconds, scaled by σ(z) of the current frame. Orientations get
 * a small AR(1) rotation (orientationSigmaDegrees per axis) on the left.
 */
export const NOISE_MODEL = Object.freeze({
  /** a in σ_xy = a + b·z², millimetres. */
  lateralBaseMm: 0.3,
  /** b in σ_xy = a + b·z², millimetres per square metre. */
  lateralPerSquareMetreMm: 1.2,
  /** σ_z / σ_xy. */
  depthFactor: 1.6,
  /** AR(1) time constant, seconds: the jitter wanders over a few frames instead of flickering. */
  correlationSeconds: 0.15,
  /** Per-axis standard deviation of the orientation noise rotation, degrees. */
  orientationSigmaDegrees: 1.5,
});

/** Per sensor joint (NiTE2 order): noise factor. Extremities are small and move fast, so they jitter more. */
export const JOINT_NOISE_FACTOR: Float64Array = (() => {
  const factors = new Float64Array(SENSOR_JOINT_COUNT).fill(1);
  factors[SENSOR_INDEX.neck] = 0.8;
  factors[SENSOR_INDEX.torso] = 0.8;
  factors[SENSOR_INDEX.leftElbow] = factors[SENSOR_INDEX.rightElbow] = 1.15;
  factors[SENSOR_INDEX.leftKnee] = factors[SENSOR_INDEX.rightKnee] = 1.15;
  factors[SENSOR_INDEX.leftHand] = factors[SENSOR_INDEX.rightHand] = 1.4;
  factors[SENSOR_INDEX.leftFoot] = factors[SENSOR_INDEX.rightFoot] = 1.3;
  return factors;
})();

/** σ of the x and y position noise at depth z (metres) for a joint of factor 1, millimetres. */
export function lateralSigmaMm(depthMetres: number): number {
  return NOISE_MODEL.lateralBaseMm + NOISE_MODEL.lateralPerSquareMetreMm * depthMetres * depthMetres;
}

/** σ of the z (depth) position noise at depth z (metres) for a joint of factor 1, millimetres. */
export function depthSigmaMm(depthMetres: number): number {
  return NOISE_MODEL.depthFactor * lateralSigmaMm(depthMetres);
}

/** Stateful noise generator: one call per frame, in frame order. */
export interface SensorNoise {
  /**
   * Advances the noise by one frame and writes the noisy pose: positions [15×3] mm and
   * orientations [15×4] (sensor space), read from `truth*` at joint offset `frameOffset`
   * (frame index × 15). Hands and feet keep the identity orientation.
   */
  nextFrame(truthPositions: Float64Array, truthOrientations: Float64Array, frameOffset: number, outPositions: Float64Array, outOrientations: Float64Array): void;
}

/**
 * Creates the noise process. `scale` multiplies every σ (1 = the model above, 0 = no noise,
 * for tests); `fps` is the frame rate the AR(1) coefficient is computed for.
 */
export function createSensorNoise(rng: Rng, scale: number, fps: number): SensorNoise {
  const count = SENSOR_JOINT_COUNT * 3;
  const positionState = new Float64Array(count);
  const rotationState = new Float64Array(count);
  const phi = Math.exp(-1 / (fps * NOISE_MODEL.correlationSeconds));
  const innovation = Math.sqrt(1 - phi * phi);
  const rotationSigma = (NOISE_MODEL.orientationSigmaDegrees * Math.PI) / 180;
  let started = false;
  return {
    nextFrame(truthPositions, truthOrientations, frameOffset, outPositions, outOrientations) {
      // Stationary start: the first frame draws from the marginal distribution directly.
      for (let k = 0; k < count; k++) {
        positionState[k] = started ? phi * positionState[k] + innovation * rng.gaussian() : rng.gaussian();
        rotationState[k] = started ? phi * rotationState[k] + innovation * rng.gaussian() : rng.gaussian();
      }
      started = true;
      for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
        const p = (frameOffset + j) * 3;
        const depthMetres = Math.max(truthPositions[p + 2], 0) / 1000;
        const lateral = scale * JOINT_NOISE_FACTOR[j] * lateralSigmaMm(depthMetres);
        outPositions[j * 3] = truthPositions[p] + lateral * positionState[j * 3];
        outPositions[j * 3 + 1] = truthPositions[p + 1] + lateral * positionState[j * 3 + 1];
        outPositions[j * 3 + 2] = truthPositions[p + 2] + NOISE_MODEL.depthFactor * lateral * positionState[j * 3 + 2];
        const q = (frameOffset + j) * 4;
        if (SENSOR_ORIENTATION_BONE[j] < 0 || scale === 0) {
          for (let c = 0; c < 4; c++) outOrientations[j * 4 + c] = truthOrientations[q + c];
          continue;
        }
        rotateByVector(
          truthOrientations,
          q,
          scale * rotationSigma * rotationState[j * 3],
          scale * rotationSigma * rotationState[j * 3 + 1],
          scale * rotationSigma * rotationState[j * 3 + 2],
          outOrientations,
          j * 4,
        );
      }
    },
  };
}

/** out = exp(v)·q: q rotated on the left by the rotation vector v (radians). `out` may alias `q`. */
export function rotateByVector(q: ArrayLike<number>, qOffset: number, vx: number, vy: number, vz: number, out: Float64Array, outOffset: number): void {
  const angle = Math.hypot(vx, vy, vz);
  const s = angle < 1e-12 ? 0.5 : Math.sin(angle / 2) / angle;
  const ax = vx * s;
  const ay = vy * s;
  const az = vz * s;
  const aw = Math.cos(angle / 2);
  const bx = q[qOffset];
  const by = q[qOffset + 1];
  const bz = q[qOffset + 2];
  const bw = q[qOffset + 3];
  let x = aw * bx + ax * bw + ay * bz - az * by;
  let y = aw * by - ax * bz + ay * bw + az * bx;
  let z = aw * bz + ax * by - ay * bx + az * bw;
  let w = aw * bw - ax * bx - ay * by - az * bz;
  const norm = Math.hypot(x, y, z, w);
  const sign = w < 0 ? -1 : 1;
  x = (sign * x) / norm;
  y = (sign * y) / norm;
  z = (sign * z) / norm;
  w = (sign * w) / norm;
  out[outOffset] = x;
  out[outOffset + 1] = y;
  out[outOffset + 2] = z;
  out[outOffset + 3] = w;
}
