import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX } from '../../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { HingeMemory, hingeCue } from '../../../src/synthesis/reliability/hingeCue';

const J = SENSOR_INDEX;

describe('hingeCue', () => {
  it('must fail the foot of a knee bent backwards when the leg got shorter, and spare it when it did not', () => {
    const memory = new HingeMemory();
    const positions = new Float32Array(45);
    const coverage = new Float32Array(BONE_COUNT);
    const trusted = new Uint8Array(BONE_COUNT).fill(1);
    const candidate = new Uint8Array(15).fill(1);
    const out = new Float32Array(15);
    positions.set([0.1, 0, 0], J.leftHip * 3);
    positions.set([0.1, -0.84, 0], J.leftFoot * 3);
    hingeCue(positions, coverage, trusted, candidate, 0.015, memory, out);
    expect(out[J.leftFoot]).toBe(0);
    // The knee bends the impossible way; the foot was pulled up 3 cm.
    coverage[BONE_INDEX.leftLowerLeg] = 1.5;
    positions.set([0.1, -0.81, 0], J.leftFoot * 3);
    hingeCue(positions, coverage, trusted, candidate, 0.015, memory, out);
    expect(out[J.leftFoot]).toBe(1.5);
    // A flipped knee with the foot where it was: only the knee is wrong.
    positions.set([0.1, -0.835, 0], J.leftFoot * 3);
    hingeCue(positions, coverage, trusted, candidate, 0.015, memory, out);
    expect(out[J.leftFoot]).toBe(0);
  });
});
