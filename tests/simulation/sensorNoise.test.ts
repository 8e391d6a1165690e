import { describe, expect, it } from 'vitest';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { createRng } from '../../src/math/rng';
import { createSensorNoise, depthSigmaMm, JOINT_NOISE_FACTOR, lateralSigmaMm, NOISE_MODEL } from '../../src/simulation/sensorNoise';
import { simulateRecording } from '../../src/simulation/simulateRecording';
import { reportedJoint, truthPosition } from './recordingAccess';
import { gestureClip } from './syntheticClip';

const clip = gestureClip(20);

/** RMS of the reported − true position per axis, each joint divided by its noise factor, mm. */
function measuredNoise(distanceMetres: number): { rms: [number, number, number]; meanDepthMetres: number; lag1: number } {
  const recording = simulateRecording(clip, { scenario: 'clean', seed: 21, distanceMetres });
  const sums = [0, 0, 0];
  let depth = 0;
  let count = 0;
  let lagProduct = 0;
  let lagSquares = 0;
  let previous: number[] | null = null;
  for (const frame of recording.frames) {
    const errors: number[] = [];
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const joint = reportedJoint(frame, j);
      const truth = truthPosition(frame, j);
      for (let axis = 0; axis < 3; axis++) {
        const error = (joint[axis] - truth[axis]) / JOINT_NOISE_FACTOR[j];
        sums[axis] += error * error;
        errors.push(error);
      }
      depth += truth[2] / 1000;
      count++;
    }
    if (previous !== null) {
      for (let k = 0; k < errors.length; k++) {
        lagProduct += errors[k] * previous[k];
        lagSquares += errors[k] * errors[k];
      }
    }
    previous = errors;
  }
  return { rms: sums.map((sum) => Math.sqrt(sum / count)) as [number, number, number], meanDepthMetres: depth / count, lag1: lagProduct / lagSquares };
}

describe('sensorNoise', () => {
  it('must model about 3 mm at 1.5 m and 15 mm at 3.5 m, depth noisier than x and y', () => {
    expect(lateralSigmaMm(1.5)).toBeCloseTo(3, 1);
    expect(lateralSigmaMm(3.5)).toBeCloseTo(15, 1);
    expect(depthSigmaMm(2.5)).toBeCloseTo(NOISE_MODEL.depthFactor * lateralSigmaMm(2.5), 9);
  });

  it('must grow with distance in simulated recordings as the model says', () => {
    const near = measuredNoise(1.5);
    const far = measuredNoise(3.5);
    for (const measured of [near, far]) {
      const expected = lateralSigmaMm(measured.meanDepthMetres);
      expect(measured.rms[0] / expected).toBeGreaterThan(0.75);
      expect(measured.rms[0] / expected).toBeLessThan(1.3);
      expect(measured.rms[1] / expected).toBeGreaterThan(0.75);
      expect(measured.rms[1] / expected).toBeLessThan(1.3);
      expect(measured.rms[2] / measured.rms[0]).toBeGreaterThan(1.3);
      expect(measured.rms[2] / measured.rms[0]).toBeLessThan(2);
    }
    expect(far.rms[0] / near.rms[0]).toBeGreaterThan(3.5);
  });

  it('must be correlated in time with the documented time constant', () => {
    const { lag1 } = measuredNoise(2.5);
    const phi = Math.exp(-1 / (30 * NOISE_MODEL.correlationSeconds));
    expect(lag1).toBeGreaterThan(phi - 0.08);
    expect(lag1).toBeLessThan(phi + 0.08);
  });

  it('must add nothing when its scale is 0 and keep hands and feet at the identity orientation', () => {
    const noise = createSensorNoise(createRng(1), 0, 30);
    const truthPositions = Float64Array.from({ length: SENSOR_JOINT_COUNT * 3 }, (_, k) => 1000 + k);
    const truthOrientations = new Float64Array(SENSOR_JOINT_COUNT * 4);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) truthOrientations[j * 4 + 3] = 1;
    const positions = new Float64Array(SENSOR_JOINT_COUNT * 3);
    const orientations = new Float64Array(SENSOR_JOINT_COUNT * 4);
    noise.nextFrame(truthPositions, truthOrientations, 0, positions, orientations);
    expect(positions).toEqual(truthPositions);
    expect(orientations).toEqual(truthOrientations);
  });
});
