import type { SegmentDatabaseContent } from './SegmentDatabase';

export interface DatabaseSummary {
  clips: number;
  frames: number;
  seconds: number;
  segments: number;
  segmentLength: { min: number; median: number; mean: number; max: number };
  /** Segment length histogram: frames → count, in bins of 5 frames ("0-4", "5-9", ...). */
  histogram: Record<string, number>;
}

/** Counts and the segment length histogram printed by build-segments. */
export function summarizeDatabase(content: SegmentDatabaseContent): DatabaseSummary {
  const lengths: number[] = [];
  for (let s = 0; s < content.segmentRanges.length; s += 3) lengths.push(content.segmentRanges[s + 1] - content.segmentRanges[s]);
  lengths.sort((a, b) => a - b);
  const histogram: Record<string, number> = {};
  for (const length of lengths) {
    const bin = Math.floor(length / 5) * 5;
    const key = `${bin}-${bin + 4}`;
    histogram[key] = (histogram[key] ?? 0) + 1;
  }
  const frames = content.rootPositions.length / 3;
  return {
    clips: content.clipRanges.length / 2,
    frames,
    seconds: frames / content.meta.fps,
    segments: lengths.length,
    segmentLength: {
      min: lengths[0] ?? 0,
      median: lengths[Math.floor(lengths.length / 2)] ?? 0,
      mean: lengths.reduce((a, b) => a + b, 0) / Math.max(1, lengths.length),
      max: lengths[lengths.length - 1] ?? 0,
    },
    histogram,
  };
}
