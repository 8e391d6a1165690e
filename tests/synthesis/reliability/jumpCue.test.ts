import { describe, expect, it } from 'vitest';
import { JumpMemory, jumpCue } from '../../../src/synthesis/reliability/jumpCue';

const settings = { limits: new Float32Array(15).fill(0.05), limitFps: 30, margin: 1.3, noiseSigmas: 0, absolute: 0.3, returnFraction: 0.5, maxFrames: 10, referenceFrames: 3 };

/** Runs joint 6 through a sequence of y positions (m); the body centre stays put. */
function run(ys: number[], maxFrames = 10): { scores: number[]; returned: number[] } {
  const memory = new JumpMemory();
  const positions = new Float32Array(45);
  const previous = new Float32Array(45);
  const centre = new Float64Array(3);
  const candidate = new Uint8Array(15).fill(1);
  const run = new Int32Array(15).fill(10);
  const exempt = new Uint8Array(15);
  const score = new Float32Array(15);
  const returned = new Uint8Array(15);
  const out = { scores: [] as number[], returned: [] as number[] };
  ys.forEach((y, frame) => {
    positions[6 * 3 + 1] = y;
    jumpCue(positions, centre, previous, centre, candidate, run, frame > 0 ? candidate : new Uint8Array(15), exempt, 1 / 30, 2.5, { ...settings, maxFrames }, memory, score, returned);
    out.scores.push(Number(score[6].toFixed(2)));
    out.returned.push(returned[6]);
    previous.set(positions);
  });
  return out;
}

describe('jumpCue', () => {
  it('must fail a 30 cm jump for every frame it lasts and clear it when the joint comes back', () => {
    const { scores, returned } = run([0, 0.01, 0.31, 0.31, 0.32, 0.02, 0.02]);
    expect(scores[1]).toBeLessThan(1);
    expect(scores.slice(2, 5).every((s) => s >= 1)).toBe(true);
    expect(scores[5]).toBe(0);
    expect(returned[5]).toBe(1);
  });

  it('must recognise a return by the jump back even when the limb moved meanwhile', () => {
    const { scores, returned } = run([0, 0, 0.3, 0.33, 0.36, 0.09]);
    expect(scores[4]).toBe(2);
    expect(returned[5]).toBe(1);
  });

  it('must accept a joint that never comes back after maxFrames', () => {
    const { scores } = run([0, 0, 0.3, 0.3, 0.3, 0.3, 0.3], 3);
    expect(scores.slice(2, 5).every((s) => s >= 1)).toBe(true);
    expect(scores[6]).toBeLessThan(1);
  });
});
