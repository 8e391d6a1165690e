import { describe, expect, it } from 'vitest';
import { SENSOR_INDEX } from '../../../src/skeleton/sensorJoints';
import { SwapMemory, swapCue } from '../../../src/synthesis/reliability/swapCue';

const J = SENSOR_INDEX;
const settings = { minimumSeparation: 0.08, crossedFraction: 0.4, maxFrames: 90 };

describe('swapCue', () => {
  it('must fail both hands while the tracker has them swapped, and stop when it swaps back', () => {
    const memory = new SwapMemory();
    const centre = new Float64Array(3);
    const all = new Uint8Array(15).fill(1);
    const score = new Float32Array(15);
    const exchanged = new Uint8Array(15);
    let previous = new Float32Array(45);
    const left = [0.3, 0, 0];
    const right = [-0.3, 0, 0];
    const swappedAt = [false, false, true, true, true, false, false];
    const scores: number[] = [];
    const exchanges: number[] = [];
    swappedAt.forEach((swapped, frame) => {
      const positions = new Float32Array(45);
      // Both hands drift 1 cm per frame; the tracker reports them exchanged in frames 2–4.
      positions.set((swapped ? right : left).map((v, c) => v + (c === 1 ? 0.01 * frame : 0)), J.leftHand * 3);
      positions.set((swapped ? left : right).map((v, c) => v + (c === 1 ? 0.01 * frame : 0)), J.rightHand * 3);
      swapCue(positions, centre, previous, centre, all, frame > 0 ? all : new Uint8Array(15), settings, memory, score, exchanged);
      scores.push(score[J.leftHand] + score[J.rightHand]);
      exchanges.push(exchanged[J.leftHand]);
      previous = positions;
    });
    expect(scores).toEqual([0, 0, 4, 4, 4, 0, 0]);
    expect(exchanges).toEqual([0, 0, 1, 0, 0, 1, 0]);
  });

  it('must not see a swap in two joints that are together', () => {
    const memory = new SwapMemory();
    const centre = new Float64Array(3);
    const all = new Uint8Array(15).fill(1);
    const score = new Float32Array(15);
    const exchanged = new Uint8Array(15);
    const a = new Float32Array(45);
    const b = new Float32Array(45);
    a.set([0.02, 0, 0], J.leftFoot * 3);
    a.set([-0.02, 0, 0], J.rightFoot * 3);
    b.set([-0.02, 0, 0], J.leftFoot * 3);
    b.set([0.02, 0, 0], J.rightFoot * 3);
    swapCue(b, centre, a, centre, all, all, settings, memory, score, exchanged);
    expect(score[J.leftFoot]).toBe(0);
  });
});
