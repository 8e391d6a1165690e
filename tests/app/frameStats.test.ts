import { describe, expect, it } from 'vitest';
import { FrameStats } from '../../src/app/frameStats';
import { LatencySamples, percentileOf } from '../../src/app/latencySamples';
import { RollingMean } from '../../src/app/rollingMean';

describe('RollingMean', () => {
  it('must average the last N samples and skip non-finite ones', () => {
    const mean = new RollingMean(3);
    expect(mean.mean).toBeNaN();
    [1, 2, 3].forEach((v) => mean.add(v));
    expect(mean.mean).toBe(2);
    mean.add(Number.NaN);
    mean.add(10);
    expect(mean.mean).toBe(5);
    expect(mean.count).toBe(3);
    mean.clear();
    expect(mean.mean).toBeNaN();
    expect(() => new RollingMean(0)).toThrow(RangeError);
  });
});

describe('LatencySamples', () => {
  it('must keep the newest samples in order and give their percentiles', () => {
    const samples = new LatencySamples(4);
    [5, 1, 4, 2, 3].forEach((v) => samples.add(v));
    expect(samples.toArray()).toEqual([1, 4, 2, 3]);
    expect(samples.total).toBe(5);
    // Sorted 1, 2, 3, 4: index ⌊0.5 · 4⌋ = 2 (math/statistics.ts: the upper middle of an even count).
    expect(samples.percentile(50)).toBe(3);
    expect(samples.percentile(100)).toBe(4);
    expect(samples.percentile(0)).toBe(1);
  });

  it('must compute percentiles without modifying the input', () => {
    const input = [9, 1, 8, 2, 7, 3, 6, 4, 5, 10];
    // The value at index ⌊p·n⌋ of the sorted samples (math/statistics.ts).
    expect(percentileOf(input, 50)).toBe(6);
    expect(percentileOf(input, 99)).toBe(10);
    expect(percentileOf(input, 80)).toBe(9);
    expect(input[0]).toBe(9);
    expect(percentileOf([], 50)).toBeNaN();
  });
});

describe('FrameStats', () => {
  it('must count display frames of the last second', () => {
    const stats = new FrameStats();
    for (let i = 0; i <= 120; i++) stats.noteFrame(i * (1000 / 60), 1, false, 0, Number.NaN);
    expect(stats.fps).toBe(60);
  });

  it('must measure frame age, wire age, worker and main-thread time, and the first posed frame', () => {
    const stats = new FrameStats();
    stats.noteFrame(10, 0.5, false, 0, Number.NaN);
    expect(stats.firstPosedFrameAt).toBeNull();
    stats.notePose(2.5, 3);
    stats.notePoseShown(1_000, 1_004, 0.25);
    stats.notePose(3.5, 2);
    stats.notePoseShown(1_033, 1_036, 0.25);
    stats.noteFrame(26, 2, true, 20, 12);
    stats.noteFrame(42, 4, true, 30, 14);
    const snapshot = stats.snapshot();
    // Drawn when the first posed frame's callback (2 ms, the render included) returned.
    expect(snapshot.firstPosedFrameAt).toBe(28);
    expect(snapshot.framesPosed).toBe(2);
    expect(snapshot.posesReceived).toBe(2);
    expect(snapshot.frameAgeMs).toBe(9);
    expect(snapshot.wireAgeMs).toBe(13);
    expect(snapshot.workerMs).toBe(3);
    expect(snapshot.mainThreadMs).toBeCloseTo(6.5 / 3, 9);
    // Posed frames and the poses applied on arrival both count as main-thread time.
    expect(snapshot.mainThreadMsTotal).toBe(6.5);
    expect(snapshot.sensorToPoseP50Ms).toBe(4);
    expect(snapshot.sensorToPoseP99Ms).toBe(4);
    expect(snapshot.workerRoundTripP50Ms).toBe(3);
    expect(snapshot.workerRoundTripP99Ms).toBe(3);
  });

  it('must not record a sensor-to-pose sample without sentAt, nor for a pose that was not applied', () => {
    const stats = new FrameStats();
    stats.notePose(1, 1);
    stats.notePoseShown(undefined, 5, 0.1);
    expect(stats.posesReceived).toBe(1);
    expect(stats.sensorToPose.total).toBe(0);
    expect(stats.snapshot().sensorToPoseP99Ms).toBeNaN();
  });
});
