import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { boneLengthCue, CALIBRATION_MAX_RATIO, CALIBRATION_MIN_RATIO, CALIBRATION_MIN_SAMPLES, CALIBRATION_SAMPLES, CANONICAL_EDGE_LENGTHS, EDGE_COUNT, EDGE_JOINTS, EDGE_WARM_UP_SAMPLES, EdgeLengths, RECALIBRATE_AFTER } from '../../../src/synthesis/reliability/boneLengthCue';

const J = SENSOR_INDEX;
const FOREARM = (() => {
  for (let e = 0; e < EDGE_COUNT; e++) if (EDGE_JOINTS[e * 2] === J.leftElbow && EDGE_JOINTS[e * 2 + 1] === J.leftHand) return e;
  throw new Error('no forearm edge');
})();

function withForearm(length: number): Float32Array {
  const positions = new Float32Array(45);
  positions.set([0.3, 1.2, -2], J.leftElbow * 3);
  positions.set([0.3 + length, 1.2, -2], J.leftHand * 3);
  return positions;
}

/** The forearm's length score at `factor` × its canonical length, every joint a candidate, 2 m away. */
function forearmScore(lengths: EdgeLengths, factor: number): number {
  const score = new Float32Array(EDGE_COUNT);
  boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * factor), new Uint8Array(15).fill(1), lengths, 1, 2, 0.1, 3, score);
  return score[FOREARM];
}

describe('boneLengthCue', () => {
  it('must learn an edge from reliable frames and fail a stretched one', () => {
    const lengths = new EdgeLengths();
    const reliable = new Uint8Array(15).fill(1);
    for (let f = 0; f < EDGE_WARM_UP_SAMPLES; f++) lengths.learn(withForearm(0.31), reliable, 1);
    expect(lengths.current(FOREARM, 1)).toBeCloseTo(0.31, 5);
    const score = new Float32Array(EDGE_COUNT);
    const candidate = new Uint8Array(15).fill(1);
    // Tolerance at 1 m from the sensor: 10 % of 0.31 m plus 3σ(1 m) = 0.031 + 0.0102 m.
    boneLengthCue(withForearm(0.31), candidate, lengths, 1, 1, 0.1, 3, score);
    expect(score[FOREARM]).toBeCloseTo(0, 4);
    boneLengthCue(withForearm(0.33), candidate, lengths, 1, 1, 0.1, 3, score);
    expect(score[FOREARM]).toBeCloseTo(0.02 / 0.0412, 2);
    boneLengthCue(withForearm(0.45), candidate, lengths, 1, 1, 0.1, 3, score);
    expect(score[FOREARM]).toBeCloseTo((0.45 - 0.31) / (0.031 + 3 * (0.0007 + 0.0027)), 3);
    expect(score[FOREARM]).toBeGreaterThan(1);
  });

  it('must fail only lengths the calibration would refuse while the length is still the canonical guess', () => {
    const lengths = new EdgeLengths();
    const score = new Float32Array(EDGE_COUNT);
    const candidate = new Uint8Array(15).fill(1);
    // 1.7 × canonical (Kinect v1's torso–neck is that long): a tracker's own length, not a failure.
    boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * 1.7), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBe(0);
    // Past CALIBRATION_MAX_RATIO (and below CALIBRATION_MIN_RATIO) it fails at once.
    boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * CALIBRATION_MAX_RATIO * 1.6), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBeGreaterThan(1);
    boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * CALIBRATION_MIN_RATIO * 0.3), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBeGreaterThan(1);
    candidate[J.leftHand] = 0;
    boneLengthCue(withForearm(1), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBe(0);
  });

  it('must use the calibration\'s first median with a wide tolerance until the calibration ends', () => {
    const lengths = new EdgeLengths();
    const steady = new Uint8Array(15).fill(1);
    const noFailure = new Float32Array(EDGE_COUNT);
    const canonical = CANONICAL_EDGE_LENGTHS[FOREARM];
    for (let f = 0; f < CALIBRATION_MIN_SAMPLES; f++) lengths.calibrate(withForearm(canonical), steady, 1, noFailure);
    expect(lengths.guessing(FOREARM)).toBe(false);
    expect(lengths.unlearned(FOREARM)).toBe(true);
    // 20 % longer: within the 10 % + 30 % tolerance of a length not calibrated to the end.
    expect(forearmScore(lengths, 1.2)).toBeLessThan(0.6);
    expect(forearmScore(lengths, 1.7)).toBeGreaterThan(1);
  });

  it('must calibrate an edge to this person\'s length from tracked frames, robust to a minority of bad samples', () => {
    const lengths = new EdgeLengths();
    const steady = new Uint8Array(15).fill(1);
    const noFailure = new Float32Array(EDGE_COUNT);
    const canonical = CANONICAL_EDGE_LENGTHS[FOREARM];
    // 1.5 × canonical: far outside the canonical guess's tolerance; a fifth of the samples glitched long.
    for (let f = 0; f < CALIBRATION_SAMPLES; f++) lengths.calibrate(withForearm(f % 5 === 0 ? canonical * 1.9 : canonical * 1.5), steady, 1, noFailure);
    expect(lengths.calibrated(FOREARM)).toBe(true);
    expect(lengths.current(FOREARM, 1)).toBeCloseTo(canonical * 1.5, 6);
    expect(forearmScore(lengths, 1.5)).toBe(0);
    expect(forearmScore(lengths, 1.9)).toBeGreaterThan(1);
  });

  it('must use the running median while calibrating, ignore joints that are not steady, and measure again an edge that keeps failing', () => {
    const lengths = new EdgeLengths();
    const steady = new Uint8Array(15).fill(1);
    const failing = new Float32Array(EDGE_COUNT);
    const canonical = CANONICAL_EDGE_LENGTHS[FOREARM];
    steady[J.leftHand] = 0;
    for (let f = 0; f < CALIBRATION_SAMPLES; f++) lengths.calibrate(withForearm(canonical * 1.5), steady, 1, failing);
    expect(lengths.calibrationCount[FOREARM]).toBe(0);
    steady[J.leftHand] = 1;
    for (let f = 0; f < CALIBRATION_MIN_SAMPLES; f++) lengths.calibrate(withForearm(canonical * 1.4), steady, 1, failing);
    expect(lengths.unlearned(FOREARM)).toBe(true);
    expect(lengths.current(FOREARM, 1)).toBeCloseTo(canonical * 1.4, 6);
    for (let f = CALIBRATION_MIN_SAMPLES; f < CALIBRATION_SAMPLES; f++) lengths.calibrate(withForearm(canonical * 1.4), steady, 1, failing);
    expect(lengths.unlearned(FOREARM)).toBe(false);
    // The person is in fact 1.2 × canonical (the calibration saw a bad take): after 5 s of failures it starts again.
    failing[FOREARM] = 2;
    for (let f = 0; f < RECALIBRATE_AFTER; f++) lengths.calibrate(withForearm(canonical * 1.2), steady, 1, failing);
    failing[FOREARM] = 0;
    for (let f = 0; f < CALIBRATION_SAMPLES; f++) lengths.calibrate(withForearm(canonical * 1.2), steady, 1, failing);
    expect(lengths.current(FOREARM, 1)).toBeCloseTo(canonical * 1.2, 6);
  });
});
