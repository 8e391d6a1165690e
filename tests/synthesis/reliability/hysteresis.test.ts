import { describe, expect, it } from 'vitest';
import { Hysteresis } from '../../../src/synthesis/reliability/hysteresis';

const settings = { returnFrames: 2, reacquireFrames: 0, returnLevel: 0.8 };

function run(scores: number[], cleared: number[] = []): number[] {
  const hysteresis = new Hysteresis();
  const candidate = new Uint8Array(15).fill(1);
  const score = new Float32Array(15);
  const clearedMask = new Uint8Array(15);
  return scores.map((value, frame) => {
    score[0] = value;
    clearedMask[0] = cleared.includes(frame) ? 1 : 0;
    return hysteresis.update(candidate, score, clearedMask, settings)[0];
  });
}

describe('Hysteresis', () => {
  it('must not flicker when the score hovers around the threshold', () => {
    expect(run([0.2, 1.1, 0.9, 1.1, 0.9, 1.05, 0.95, 0.9])).toEqual([1, 0, 0, 0, 0, 0, 0, 0]);
  });

  it('must need returnFrames passing frames to come back after a cue failure', () => {
    expect(run([1.5, 0.5, 0.5, 0.5])).toEqual([0, 0, 1, 1]);
    expect(run([1.5, 0.5, 0.85, 0.5, 0.5])).toEqual([0, 0, 0, 0, 1]);
  });

  it('must trust a joint again at once when its failure was explained away', () => {
    expect(run([2, 2, 0.3, 0.3], [2])).toEqual([0, 0, 1, 1]);
  });

  it('must take a joint back right after the tracker found it again', () => {
    const hysteresis = new Hysteresis();
    const candidate = new Uint8Array(15).fill(1);
    const score = new Float32Array(15);
    const none = new Uint8Array(15);
    candidate[3] = 0;
    expect(hysteresis.update(candidate, score, none, settings)[3]).toBe(0);
    candidate[3] = 1;
    expect(hysteresis.update(candidate, score, none, settings)[3]).toBe(1);
  });
});
