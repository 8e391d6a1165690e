import { describe, expect, it } from 'vitest';
import { MetricsAccumulator } from '../../src/evaluation/MetricsAccumulator';

function mask(indices: number[]): Uint8Array {
  const out = new Uint8Array(15);
  for (const index of indices) out[index] = 1;
  return out;
}

describe('MetricsAccumulator', () => {
  it('must count detections over the present joints and pool recordings pair by pair', () => {
    const truth = new Float64Array(45);
    const predicted = new Float64Array(45);
    predicted[0] = 10; // joint 0 off by 10 mm
    const a = new MetricsAccumulator(true);
    const all = mask(Array.from({ length: 15 }, (_, j) => j));
    // Corrupt: 0 and 1. Rejected: 0 and 2. Joint 14 is not present.
    a.addFrame(predicted, truth, mask([14]), mask([0, 1]), mask(Array.from({ length: 14 }, (_, j) => j)), mask([0, 2]));
    const json = a.toJson();
    expect(json.detect).toEqual({ precision: 0.5, recall: 0.5, f1: 0.5 });
    expect(json.rejected_rate).toBeCloseTo(2 / 14, 5);
    expect(json.mpjpe_mm).toBeCloseTo(10 / 15, 2);
    expect(json.mpjpe_filled_mm).toBeCloseTo(10 / 3, 2);
    expect(json.mpjpe_corrupt_mm).toBeCloseTo(5, 2);
    const b = new MetricsAccumulator(true);
    b.addFrame(truth, truth, mask([]), mask([]), all, mask([]));
    b.merge(a);
    expect(b.toJson().mpjpe_mm).toBeCloseTo(10 / 30, 2);
  });

  it('must count frames without truth for rejected_rate and jitter only', () => {
    const truth = new Float64Array(45);
    const predicted = new Float64Array(45).fill(7);
    const a = new MetricsAccumulator(true);
    const present = mask(Array.from({ length: 10 }, (_, j) => j));
    a.addFrame(predicted, null, mask([]), mask([0]), present, mask([0, 1]));
    a.addJitter(150, null);
    const json = a.toJson();
    expect(json.mpjpe_mm).toBeNull();
    expect(json.mpjpe_filled_mm).toBeNull();
    expect(json.mpjpe_corrupt_mm).toBeNull();
    expect(json.mpjpe_lower_mm).toBeNull();
    expect(json.truth_jitter).toBeNull();
    expect(json.detect).toBeNull();
    expect(json.rejected_rate).toBeCloseTo(2 / 10, 5);
    expect(json.jitter).toBe(10);
    // Pooled with a frame that has truth: the truth-based fields come from that frame alone.
    a.addFrame(truth, truth, mask([]), mask([]), mask(Array.from({ length: 15 }, (_, j) => j)), mask([]));
    a.addJitter(0, 30);
    const pooled = a.toJson();
    expect(pooled.mpjpe_mm).toBe(0);
    expect(pooled.detect).toEqual({ precision: null, recall: null, f1: null });
    expect(pooled.rejected_rate).toBeCloseTo(2 / 25, 5);
    expect(pooled.jitter).toBe(5);
    expect(pooled.truth_jitter).toBe(2);
  });

  it('must leave out what it cannot compute', () => {
    const json = new MetricsAccumulator(true).toJson();
    expect(json).toEqual({
      mpjpe_mm: null,
      mpjpe_filled_mm: null,
      mpjpe_corrupt_mm: null,
      mpjpe_lower_mm: null,
      jitter: null,
      truth_jitter: null,
      detect: { precision: null, recall: null, f1: null },
      rejected_rate: null,
      ms_per_frame: { median: null, p99: null },
    });
    expect(new MetricsAccumulator(false).toJson().detect).toBeNull();
  });
});
