import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import type { DatabaseFrames } from './databaseFrames';

/** The result of the connection search: the segment and frame to play next. */
export interface Connection {
  segment: number;
  frame: number;
  cost: number;
}

/**
 * Equation 4 (method.md §2.4.2): for each candidate segment k, the frame f that connects most
 * smoothly with the last d output frames,
 *   C(k, f) = Σ_j Σ_{l=1..d} w_j · (1 − |r_j(t − l) · s_kj(f − l)|),
 * over body-space rotations (the same rotation distance as the k-NN search); frames before the
 * clip's start are clamped to its first frame. The best (k, f) over all candidates wins.
 * Each candidate's frames are decoded once into a preallocated window; sums stop early once
 * they exceed the best so far. No allocation per call.
 */
export class ConnectionSearch {
  private readonly database: SegmentDatabase;
  private readonly frames: DatabaseFrames;
  private readonly maxHistory: number;
  private readonly window: Float32Array;
  private readonly windowCapacity: number;

  constructor(frames: DatabaseFrames, maxHistory: number) {
    this.frames = frames;
    this.database = frames.database;
    this.maxHistory = maxHistory;
    let longest = 1;
    for (let s = 0; s < this.database.segments; s++) longest = Math.max(longest, this.database.segmentRanges[s * 3 + 1] - this.database.segmentRanges[s * 3]);
    this.windowCapacity = longest + maxHistory;
    this.window = new Float32Array(this.windowCapacity * BONE_COUNT * 4);
  }

  /**
   * history: body-space output rotations of the last frames, [maxHistory × B × 4], entry l − 1
   * holding frame t − l; historyCount of them are valid (0 → every frame costs 0 and the
   * first frame of the first candidate wins). Writes the winner into `result`.
   */
  best(candidates: Int32Array, count: number, history: Float32Array, historyCount: number, weights: Float32Array, result: Connection): void {
    const d = Math.min(historyCount, this.maxHistory);
    result.segment = -1;
    result.frame = -1;
    result.cost = Infinity;
    const ranges = this.database.segmentRanges;
    const clips = this.database.clipRanges;
    for (let c = 0; c < count; c++) {
      const segment = candidates[c];
      const start = ranges[segment * 3];
      const stop = ranges[segment * 3 + 1];
      const clipStart = clips[ranges[segment * 3 + 2] * 2];
      const first = Math.max(clipStart, start - d);
      const frames = stop - first;
      if (frames > this.windowCapacity) continue;
      if (d > 0) for (let i = 0; i < frames; i++) this.frames.bodySpace(first + i, this.window, i * BONE_COUNT * 4);
      for (let f = start; f < stop; f++) {
        let cost = 0;
        for (let l = 1; l <= d && cost < result.cost; l++) {
          const source = Math.max(clipStart, f - l) - first;
          const s = source * BONE_COUNT * 4;
          const r = (l - 1) * BONE_COUNT * 4;
          for (let b = 0; b < BONE_COUNT; b++) {
            const w = weights[b];
            if (w === 0) continue;
            const o = b * 4;
            const dot = history[r + o] * this.window[s + o] + history[r + o + 1] * this.window[s + o + 1] + history[r + o + 2] * this.window[s + o + 2] + history[r + o + 3] * this.window[s + o + 3];
            cost += w * (1 - Math.abs(dot));
          }
        }
        if (cost < result.cost) {
          result.cost = cost;
          result.segment = segment;
          result.frame = f;
        }
      }
    }
  }
}
