import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { boneLengthCue, CANONICAL_EDGE_LENGTHS, EDGE_COUNT, EDGE_JOINTS, EDGE_WARM_UP_SAMPLES, EdgeLengths } from '../../../src/synthesis/reliability/boneLengthCue';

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

  it('must use the canonical length with a wide tolerance before learning', () => {
    const lengths = new EdgeLengths();
    const score = new Float32Array(EDGE_COUNT);
    const candidate = new Uint8Array(15).fill(1);
    // 20 % longer than canonical: within the 10 % + 30 % tolerance of an edge not learned yet.
    boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * 1.2), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBeLessThan(0.5);
    boneLengthCue(withForearm(CANONICAL_EDGE_LENGTHS[FOREARM] * 1.7), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBeGreaterThan(1);
    candidate[J.leftHand] = 0;
    boneLengthCue(withForearm(1), candidate, lengths, 1, 2, 0.1, 3, score);
    expect(score[FOREARM]).toBe(0);
  });
});
