import { describe, expect, it } from 'vitest';
import { DEFAULT_THRESHOLDS, fastestFrame, minimumSplitPart, poseDistance, segmentByPoseDistance, segmentClip, splitLongSegment } from '../../src/motion/segmentation';
import { seededRandom } from '../math/quaternionHelpers';

/** Pairs [start0, stop0, start1, stop1, …] as [[start, stop], …] for readable expectations. */
function pairs(ranges: readonly number[]): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i < ranges.length; i += 2) out.push([ranges[i], ranges[i + 1]]);
  return out;
}

/**
 * Positions [frames × joints × 3] where joint `moving` travels along x with the given per-frame
 * step (speeds[t] is the distance covered from frame t − 1 to t) and every other joint is still.
 */
function motionFromSpeeds(speeds: readonly number[], joints = 3, moving = 1): Float32Array {
  const frames = speeds.length;
  const positions = new Float32Array(frames * joints * 3);
  let x = 0;
  for (let t = 0; t < frames; t++) {
    if (t > 0) x += speeds[t];
    for (let j = 0; j < joints; j++) {
      positions[(t * joints + j) * 3] = j === moving ? x : 0.1 * j;
      positions[(t * joints + j) * 3 + 1] = 0.5 * j;
    }
  }
  return positions;
}

/** Every range non-empty, in order, without gaps, from 0 to frames. */
function expectCover(ranges: readonly number[], frames: number): void {
  expect(ranges.length % 2).toBe(0);
  expect(ranges[0]).toBe(0);
  expect(ranges[ranges.length - 1]).toBe(frames);
  for (let i = 0; i < ranges.length; i += 2) {
    expect(ranges[i + 1]).toBeGreaterThan(ranges[i]);
    if (i > 0) expect(ranges[i]).toBe(ranges[i - 1]);
  }
}

describe('segmentation', () => {
  it('must sum joint distances between two frames (equation 2)', () => {
    // Two joints, each 3-4-5 apart between the frames: Σ_j |g^j(a) − g^j(b)| = 10.
    const positions = [0, 0, 0, 1, 1, 1, 3, 4, 0, 1, 4, 5];
    expect(poseDistance(positions, 2, 0, 1)).toBeCloseTo(10, 12);
    expect(poseDistance(positions, 2, 1, 0)).toBeCloseTo(10, 12);
    expect(poseDistance(positions, 2, 1, 1)).toBe(0);
  });

  it('must cut a joint moving at constant speed every ceil(g / step) frames', () => {
    for (const [g, step, frames] of [[1, 0.3, 42], [0.5, 0.07, 61], [2, 0.45, 33], [1.5, 0.011, 500]]) {
      const positions = motionFromSpeeds(new Array(frames).fill(step));
      const every = Math.ceil(g / step);
      const ranges = segmentByPoseDistance(positions, frames, 3, g);
      const expected: number[] = [];
      for (let start = 0; start < frames; start += every) expected.push(start, Math.min(frames, start + every));
      expect(pairs(ranges)).toEqual(pairs(expected));
      // With a T above the segment length equation 3 changes nothing.
      expect(segmentClip(positions, frames, 3, { gThreshold: g, tThreshold: every + 1 })).toEqual(ranges);
    }
  });

  it('must measure the distance from the segment start, not from the previous frame', () => {
    // Back and forth by 0.3 m: the distance from the start never exceeds 0.5, so nothing is cut
    // although 0.3 m is covered every frame.
    const frames = 40;
    const positions = new Float32Array(frames * 3);
    for (let t = 0; t < frames; t++) positions[t * 3] = t % 2 === 0 ? 0 : 0.3;
    expect(segmentByPoseDistance(positions, frames, 1, 0.5)).toEqual([0, frames]);
  });

  it('must join a last segment shorter than max(2, ⌊T/4⌋) frames to the one before it', () => {
    // Constant speed cuts every 4 frames; 41 frames leave a 1-frame tail [40, 41).
    const positions = motionFromSpeeds(new Array(41).fill(0.3));
    expect(pairs(segmentByPoseDistance(positions, 41, 3, 1)).at(-1)).toEqual([40, 41]);
    const ranges = segmentClip(positions, 41, 3, { gThreshold: 1, tThreshold: 8 });
    expectCover(ranges, 41);
    expect(pairs(ranges).at(-1)).toEqual([36, 41]);
    // A tail of minimumSplitPart frames or more stays as it is.
    const longer = segmentClip(motionFromSpeeds(new Array(42).fill(0.3)), 42, 3, { gThreshold: 1, tThreshold: 8 });
    expect(pairs(longer).at(-1)).toEqual([40, 42]);
  });

  it('must keep a still pose as one segment', () => {
    const frames = 25;
    const positions = motionFromSpeeds(new Array(frames).fill(0));
    expect(segmentByPoseDistance(positions, frames, 3, 0.01)).toEqual([0, frames]);
    expect(segmentClip(positions, frames, 3, { gThreshold: 0.01, tThreshold: 30 })).toEqual([0, frames]);
  });

  it('must give one range for a single frame', () => {
    expect(segmentClip(new Float32Array(3), 1, 1, { gThreshold: 1, tThreshold: 30 })).toEqual([0, 1]);
  });

  it('must find the frame of largest whole-body speed (equation 3)', () => {
    const speeds = new Array(40).fill(0.001);
    speeds[17] = 0.05;
    speeds[30] = 0.02;
    const positions = motionFromSpeeds(speeds);
    expect(fastestFrame(positions, 3, 0, 40)).toBe(17);
    expect(fastestFrame(positions, 3, 18, 40)).toBe(30);
    // The speed at frame `start` belongs to the step into the range, not inside it.
    expect(fastestFrame(positions, 3, 17, 40)).toBe(30);
  });

  it('must split a long segment at its speed peak', () => {
    const speeds = new Array(40).fill(0.001);
    speeds[17] = 0.05;
    const positions = motionFromSpeeds(speeds);
    // g so large that equation 2 never cuts: only equation 3 acts.
    expect(segmentClip(positions, 40, 3, { gThreshold: 100, tThreshold: 30 })).toEqual([0, 17, 17, 40]);
    const out: number[] = [];
    splitLongSegment(positions, 3, 0, 40, 30, out);
    expect(out).toEqual([0, 17, 17, 40]);
  });

  it('must split recursively, each part at its own peak, until every part is shorter than T', () => {
    const speeds = new Array(100).fill(0.001);
    // [0, 100) splits at 50; [0, 50) at 22; [50, 100) at 80; [50, 80) is still 30 frames: at 63.
    speeds[50] = 0.09;
    speeds[22] = 0.05;
    speeds[80] = 0.04;
    speeds[63] = 0.03;
    const positions = motionFromSpeeds(speeds);
    const ranges = segmentClip(positions, 100, 3, { gThreshold: 100, tThreshold: 30 });
    expect(pairs(ranges)).toEqual([[0, 22], [22, 50], [50, 63], [63, 80], [80, 100]]);
  });

  it('must split in the interior: a peak within max(2, ⌊T/4⌋) frames of an end is not used', () => {
    expect(minimumSplitPart(30)).toBe(7);
    expect(minimumSplitPart(4)).toBe(2);
    const speeds = new Array(40).fill(0.001);
    // The fastest step is at frame 2, where a slow segment speeds up; cutting there would leave
    // a 2-frame segment. The interior peak at 20 is used instead.
    speeds[2] = 0.09;
    speeds[38] = 0.08;
    speeds[20] = 0.03;
    const positions = motionFromSpeeds(speeds);
    expect(segmentClip(positions, 40, 3, { gThreshold: 100, tThreshold: 30 })).toEqual([0, 20, 20, 40]);
    // A still stretch has no peak at all: every split still leaves parts of at least 7 frames.
    const still = motionFromSpeeds(new Array(70).fill(0));
    const ranges = segmentClip(still, 70, 3, { gThreshold: 100, tThreshold: 30 });
    expectCover(ranges, 70);
    for (let i = 0; i < ranges.length; i += 2) {
      expect(ranges[i + 1] - ranges[i]).toBeGreaterThanOrEqual(7);
      expect(ranges[i + 1] - ranges[i]).toBeLessThan(30);
    }
  });

  it('must leave a segment of T − 1 frames whole and split one of T frames', () => {
    const speeds = new Array(30).fill(0.001);
    speeds[15] = 0.05;
    const positions = motionFromSpeeds(speeds);
    expect(segmentClip(positions, 29, 3, { gThreshold: 100, tThreshold: 30 })).toEqual([0, 29]);
    expect(segmentClip(positions, 30, 3, { gThreshold: 100, tThreshold: 30 })).toEqual([0, 15, 15, 30]);
  });

  it('must cover random motion without gaps, every part shorter than T, and leave the input unchanged', () => {
    const random = seededRandom(61);
    const joints = 22;
    const frames = 400;
    const positions = new Float32Array(frames * joints * 3);
    for (let t = 1; t < frames; t++) {
      // A random walk with bursts, like mocap that is sometimes still and sometimes fast.
      const burst = random() < 0.1 ? 0.05 : 0.004;
      for (let i = 0; i < joints * 3; i++) positions[t * joints * 3 + i] = positions[(t - 1) * joints * 3 + i] + (random() - 0.5) * burst;
    }
    const before = positions.slice();
    for (const thresholds of [DEFAULT_THRESHOLDS, { gThreshold: 0.5, tThreshold: 15 }, { gThreshold: 4, tThreshold: 60 }, { gThreshold: 50, tThreshold: 2 }]) {
      const ranges = segmentClip(positions, frames, joints, thresholds);
      expectCover(ranges, frames);
      for (let i = 0; i < ranges.length; i += 2) expect(ranges[i + 1] - ranges[i]).toBeLessThan(thresholds.tThreshold);
    }
    expect(positions).toEqual(before);
  });

  it('must throw on thresholds that cannot segment', () => {
    const positions = new Float32Array(30);
    for (const thresholds of [
      { gThreshold: 0, tThreshold: 30 },
      { gThreshold: -1, tThreshold: 30 },
      { gThreshold: Number.NaN, tThreshold: 30 },
      { gThreshold: 1, tThreshold: 1 },
      { gThreshold: 1, tThreshold: Number.NaN },
    ]) {
      expect(() => segmentClip(positions, 10, 1, thresholds)).toThrow(RangeError);
      expect(() => segmentClip(positions, 10, 1, thresholds)).toThrow(/thresholds must be g > 0 and T ≥ 2/);
    }
  });

  it('must have defaults with g > 0 and T ≥ 2', () => {
    expect(DEFAULT_THRESHOLDS.gThreshold).toBeGreaterThan(0);
    expect(Number.isInteger(DEFAULT_THRESHOLDS.tThreshold)).toBe(true);
    expect(DEFAULT_THRESHOLDS.tThreshold).toBeGreaterThanOrEqual(2);
    expect(Object.isFrozen(DEFAULT_THRESHOLDS)).toBe(true);
  });
});
