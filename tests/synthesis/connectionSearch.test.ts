import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { ConnectionSearch, type Connection } from '../../src/synthesis/connectionSearch';
import { DatabaseFrames } from '../../src/synthesis/databaseFrames';
import { smallDatabase } from './synthesisTestKit';

describe('ConnectionSearch (equation 4)', () => {
  const database = smallDatabase();
  const frames = new DatabaseFrames(database);
  const d = 5;
  const search = new ConnectionSearch(frames, d);
  const size = BONE_COUNT * 4;

  /** Equation 4 written out directly: Σ_j Σ_l w_j (1 − |r_j(t−l) · s_j(f−l)|). */
  function handCost(history: Float32Array, count: number, segment: number, f: number, weights: Float32Array): number {
    const clipStart = database.clipRanges[database.segmentRanges[segment * 3 + 2] * 2];
    const pose = new Float32Array(size);
    let cost = 0;
    for (let l = 1; l <= count; l++) {
      frames.bodySpace(Math.max(clipStart, f - l), pose);
      for (let b = 0; b < BONE_COUNT; b++) {
        const r = (l - 1) * size + b * 4;
        const dot = history[r] * pose[b * 4] + history[r + 1] * pose[b * 4 + 1] + history[r + 2] * pose[b * 4 + 2] + history[r + 3] * pose[b * 4 + 3];
        cost += weights[b] * (1 - Math.abs(dot));
      }
    }
    return cost;
  }

  it('must pick the frame whose d preceding frames equal the recent output', () => {
    const segment = 5;
    const start = database.segmentRanges[segment * 3];
    const target = start + 2;
    const history = new Float32Array(d * size);
    for (let l = 1; l <= d; l++) frames.bodySpace(target - l, history, (l - 1) * size);
    const result: Connection = { segment: -1, frame: -1, cost: 0 };
    search.best(Int32Array.from([3, segment, 9]), 3, history, d, new Float32Array(BONE_COUNT).fill(1), result);
    expect(result.segment).toBe(segment);
    expect(result.frame).toBe(target);
    expect(result.cost).toBeLessThan(1e-4); // float32 rounding over d × B terms
  });

  it('must pick the same segment and frame as a hand calculation over every candidate frame', () => {
    // History from another clip's frames, weights uneven: the minimum is not trivial.
    const history = new Float32Array(d * size);
    for (let l = 1; l <= d; l++) frames.bodySpace(database.clipRanges[3] - 3 - l * 2, history, (l - 1) * size);
    const weights = Float32Array.from({ length: BONE_COUNT }, (_, b) => 1 + (b % 3));
    const candidates = Int32Array.from([1, 4, 8, 12]);
    let best = { segment: -1, frame: -1, cost: Infinity };
    for (const segment of candidates) {
      for (let f = database.segmentRanges[segment * 3]; f < database.segmentRanges[segment * 3 + 1]; f++) {
        const cost = handCost(history, d, segment, f, weights);
        if (cost < best.cost) best = { segment, frame: f, cost };
      }
    }
    const result: Connection = { segment: -1, frame: -1, cost: 0 };
    search.best(candidates, candidates.length, history, d, weights, result);
    expect(result.segment).toBe(best.segment);
    expect(result.frame).toBe(best.frame);
    expect(result.cost).toBeCloseTo(best.cost, 6);
  });

  it('must take the first frame of the first candidate when there is no history yet', () => {
    const result: Connection = { segment: -1, frame: -1, cost: 0 };
    search.best(Int32Array.from([7, 2]), 2, new Float32Array(d * size), 0, new Float32Array(BONE_COUNT).fill(1), result);
    expect(result.segment).toBe(7);
    expect(result.frame).toBe(database.segmentRanges[7 * 3]);
  });
});
