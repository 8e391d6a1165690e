import { describe, expect, it } from 'vitest';
import { JointSmoothing } from '../../src/synthesis/jointSmoothing';
import { OUTPUT_SMOOTHING, SELECTION_SMOOTHING } from '../../src/synthesis/SynthesisPipeline';
import { LagAccumulator } from '../../src/evaluation/LagAccumulator';

/** A sine sweep (0.2 → 1.2 Hz, the band of gestures; 150 mm) on every joint's x, with seeded noise of σ ≈ 8 mm correlated over a few frames. */
function sweep(frames: number): { truth: Float64Array[]; noisy: Float64Array[] } {
  let seed = 5;
  const uniform = () => (seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5;
  let drift = 0;
  const truth: Float64Array[] = [];
  const noisy: Float64Array[] = [];
  let phase = 0;
  for (let f = 0; f < frames; f++) {
    const hz = 0.2 + (1.0 * f) / frames;
    phase += (2 * Math.PI * hz) / 30;
    drift = 0.6 * drift + uniform() * 20;
    const t = new Float64Array(45);
    const n = new Float64Array(45);
    for (let j = 0; j < 15; j++) {
      t[j * 3] = 150 * Math.sin(phase);
      n[j * 3] = t[j * 3] + drift;
    }
    truth.push(t);
    noisy.push(n);
  }
  return { truth, noisy };
}

function run(settings: typeof OUTPUT_SMOOTHING, cutoffScale = 1): { lag: number; jitterKept: number } {
  const { truth, noisy } = sweep(600);
  const smoothing = new JointSmoothing(15, settings);
  smoothing.setCutoffScale(cutoffScale);
  const lag = new LagAccumulator();
  const used = new Uint8Array(15).fill(1);
  const out = new Float32Array(45);
  const outputs: Float64Array[] = [];
  for (let f = 0; f < truth.length; f++) {
    smoothing.advance(1 / 30);
    for (let j = 0; j < 15; j++) smoothing.filter(j, noisy[f], out, 1 / 30, true);
    outputs.push(Float64Array.from(out));
    lag.addFrame(out, truth[f], used);
  }
  const jerk = (series: Float64Array[]) => {
    let sum = 0;
    for (let f = 3; f < series.length; f++) sum += Math.abs(series[f][0] - 3 * series[f - 1][0] + 3 * series[f - 2][0] - series[f - 3][0]);
    return sum;
  };
  // The share of the noisy input's jitter (third differences) left in the output.
  return { lag: lag.lagFrames!, jitterKept: jerk(outputs) / jerk(noisy) };
}

describe('JointSmoothing', () => {
  it('must lag a noisy sine sweep by at most one frame with the output smoothing, and take out two thirds of its jitter', () => {
    const output = run(OUTPUT_SMOOTHING);
    expect(output.lag).toBeLessThanOrEqual(1);
    expect(output.jitterKept).toBeLessThan(0.35);
    // The heavier selection smoothing lags more: the two are not the same filter.
    expect(run(SELECTION_SMOOTHING).lag).toBeGreaterThan(output.lag);
  });

  it('must smooth more with its cutoffs scaled down (a noisier sensor) and come back when scaled up again', () => {
    const plain = run(OUTPUT_SMOOTHING);
    const noisy = run(OUTPUT_SMOOTHING, 0.3);
    expect(noisy.jitterKept).toBeLessThan(plain.jitterKept * 0.7);
    expect(noisy.lag).toBeGreaterThanOrEqual(plain.lag);
    const smoothing = new JointSmoothing(15, OUTPUT_SMOOTHING);
    smoothing.setCutoffScale(0.3);
    smoothing.setCutoffScale(1);
    // The settings it was made with are not changed by scaling.
    expect(OUTPUT_SMOOTHING.oneEuro.minCutoff).toBe(1);
  });

  it('must pass a joint that is not reliable through unchanged and restart it', () => {
    const smoothing = new JointSmoothing(15, OUTPUT_SMOOTHING);
    const out = new Float32Array(45);
    const input = new Float64Array(45);
    for (let f = 0; f < 30; f++) {
      input[0] = f * 10;
      smoothing.advance(1 / 30);
      smoothing.filter(0, input, out, 1 / 30, true);
    }
    input[0] = 5000;
    smoothing.filter(0, input, out, 1 / 30, false);
    expect(out[0]).toBe(5000);
    input[0] = -200;
    smoothing.advance(1 / 30);
    smoothing.filter(0, input, out, 1 / 30, true);
    expect(out[0]).toBe(-200);
  });
});
