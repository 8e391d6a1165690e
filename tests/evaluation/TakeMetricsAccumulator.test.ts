import { describe, expect, it } from 'vitest';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';
import { TakeMetricsAccumulator } from '../../src/evaluation/TakeMetricsAccumulator';

function mask(indices: number[]): Uint8Array {
  const out = new Uint8Array(15);
  for (const index of indices) out[index] = 1;
  return out;
}

const ALL = mask(Array.from({ length: 15 }, (_, j) => j));
const FRAME_MS = 1000 / 30;
const still = new Float64Array(45);

describe('TakeMetricsAccumulator', () => {
  it('must count rejections per joint over the present joints only', () => {
    const take = new TakeMetricsAccumulator();
    // Joint 4 rejected in 2 of 4 frames; joint 14 never present; joint 7 present in 1 frame, rejected.
    const present = mask(Array.from({ length: 14 }, (_, j) => j));
    take.addFrame(0, still, still, present, mask([4, 7]));
    take.addFrame(FRAME_MS, still, still, mask([0, 1, 2, 3, 4]), mask([4]));
    take.addFrame(2 * FRAME_MS, still, still, mask([0, 1, 2, 3, 4]), mask([]));
    take.addFrame(3 * FRAME_MS, still, still, mask([0, 1, 2, 3, 4]), mask([]));
    take.finish(4 * FRAME_MS);
    const json = take.toJson();
    expect(Object.keys(json.rejected_by_joint)).toEqual([...SENSOR_JOINTS]);
    expect(json.rejected_by_joint.leftElbow).toBe(0.5);
    expect(json.rejected_by_joint.rightHand).toBe(1);
    expect(json.rejected_by_joint.head).toBe(0);
    expect(json.rejected_by_joint.rightFoot).toBeNull();
  });

  it('must time the longest stretch from its first frame to the frame that ends it, or one frame past the end', () => {
    const take = new TakeMetricsAccumulator();
    // Joint 0 rejected in frames 1–3 (taken again in frame 4): 3 frames = 0.1 s.
    // Joint 1 rejected in frames 0–1, missing in frame 2 (the stretch ends), rejected again 3–5 (to the end): 3 frames.
    // Joint 2 rejected in frames 2–5 and past the end: 4 frames = 0.1333 s, the longest.
    const rejections: number[][] = [[1], [0, 1], [0, 2], [0, 1, 2], [1, 2], [1, 2]];
    for (let f = 0; f < 6; f++) {
      const present = f === 2 ? mask([0, 2, 3]) : ALL;
      take.addFrame(f * FRAME_MS, still, still, present, mask(rejections[f]));
    }
    take.finish(6 * FRAME_MS);
    expect(take.toJson().longest_rejection_s).toBeCloseTo(4 / 30, 3);

    const interrupted = new TakeMetricsAccumulator();
    interrupted.addFrame(0, still, still, ALL, mask([5]));
    interrupted.addFrame(FRAME_MS, still, still, ALL, mask([5]));
    // A frame without a user ends every stretch.
    interrupted.interrupt(2 * FRAME_MS);
    interrupted.addFrame(3 * FRAME_MS, still, still, ALL, mask([5]));
    interrupted.finish(4 * FRAME_MS);
    expect(interrupted.toJson().longest_rejection_s).toBeCloseTo(2 / 30, 3);
  });

  it('must measure the deviation from the input over the joints taken, and pool by pairs and by the longest stretch', () => {
    const predicted = new Float64Array(45);
    predicted[0] = 3; // joint 0 is 5 mm off the input (3, 4, 0)
    predicted[1] = 4;
    predicted[3] = 90; // joint 1 is rejected: its 90 mm do not count
    const a = new TakeMetricsAccumulator();
    a.addFrame(0, predicted, still, ALL, mask([1]));
    a.finish(FRAME_MS);
    expect(a.toJson().sensor_deviation_mm).toBeCloseTo(5 / 14, 2);
    expect(a.toJson().longest_rejection_s).toBeCloseTo(1 / 30, 3);
    const b = new TakeMetricsAccumulator();
    b.addFrame(0, still, still, ALL, mask([]));
    b.addFrame(FRAME_MS, still, still, ALL, mask([]));
    b.finish(2 * FRAME_MS);
    b.addInputJitter(30, 3);
    expect(b.toJson().longest_rejection_s).toBe(0);
    b.merge(a);
    const pooled = b.toJson();
    expect(pooled.sensor_deviation_mm).toBeCloseTo(5 / 44, 2);
    expect(pooled.longest_rejection_s).toBeCloseTo(1 / 30, 3);
    expect(pooled.input_jitter).toBe(10);
    expect(pooled.rejected_by_joint.neck).toBeCloseTo(1 / 3, 5);
  });

  it('must leave out what it cannot compute', () => {
    const json = new TakeMetricsAccumulator().toJson();
    expect(json.longest_rejection_s).toBeNull();
    expect(json.sensor_deviation_mm).toBeNull();
    expect(json.input_jitter).toBeNull();
    expect(Object.values(json.rejected_by_joint).every((value) => value === null)).toBe(true);
  });
});
