import { describe, expect, it } from 'vitest';
import { summarizeDatabase } from '../../src/database/summarizeDatabase';
import { smallContent } from './smallDatabase';

describe('summarizeDatabase', () => {
  it('must count clips, frames, seconds and segments and describe the segment lengths', () => {
    const content = smallContent();
    // Replace the ranges with known ones: lengths 3, 7, 12, 12, 30 → median 12, mean 12.8.
    content.segmentRanges = Int32Array.from([0, 3, 0, 3, 10, 0, 10, 22, 0, 22, 34, 0, 100, 130, 1]);
    const summary = summarizeDatabase(content);
    expect(summary).toEqual({
      clips: 2,
      frames: 220,
      seconds: 220 / 30,
      segments: 5,
      segmentLength: { min: 3, median: 12, mean: 12.8, max: 30 },
      histogram: { '0-4': 1, '5-9': 1, '10-14': 2, '30-34': 1 },
    });
  });

  it('must give zeros for a database without segments', () => {
    const content = smallContent();
    content.segmentRanges = new Int32Array(0);
    expect(summarizeDatabase(content).segmentLength).toEqual({ min: 0, median: 0, mean: 0, max: 0 });
  });
});
