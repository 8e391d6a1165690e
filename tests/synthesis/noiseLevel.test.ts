import { describe, expect, it } from 'vitest';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { NoiseLevel, REFERENCE_JITTER, WARM_UP_FRAMES } from '../../src/synthesis/noiseLevel';

/** Seeded white noise of σ mm per axis on still joints; returns the noise level's estimate after `frames`. */
function estimate(sigma: number, frames: number, spoil?: (positions: Float64Array, frame: number) => void): NoiseLevel {
  let seed = 11;
  const uniform = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  const gaussian = () => Math.sqrt(-2 * Math.log(uniform())) * Math.cos(2 * Math.PI * uniform());
  const level = new NoiseLevel();
  const reliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);
  const positions = new Float64Array(SENSOR_JOINT_COUNT * 3);
  for (let f = 0; f < frames; f++) {
    for (let i = 0; i < positions.length; i++) positions[i] = 1000 + sigma * gaussian();
    spoil?.(positions, f);
    level.update(positions, reliable, 1 / 30);
  }
  return level;
}

/** Mean |third difference| of 3-D white noise of σ mm per axis, × 30³, in m/s³: σ·√20·√3-ish (a chi of 3 of σ√20). */
function expectedJitter(sigma: number): number {
  const perAxis = sigma * Math.sqrt(20);
  return (perAxis * 1.5958 * 27000) / 1000;
}

describe('NoiseLevel', () => {
  it('must start at the reference and measure the noise of still joints once warmed up', () => {
    expect(estimate(2, WARM_UP_FRAMES - 1).jitter).toBe(REFERENCE_JITTER);
    for (const sigma of [1, 4]) {
      const level = estimate(sigma, 600);
      // The median of |Δ³| over joints sits a little under its mean: within 15 %.
      expect(level.jitter).toBeGreaterThan(expectedJitter(sigma) * 0.8);
      expect(level.jitter).toBeLessThan(expectedJitter(sigma) * 1.05);
    }
    expect(estimate(4, 600).jitter).toBeGreaterThan(3.5 * estimate(1, 600).jitter);
  });

  it('must not be moved much by one joint that jumps now and then', () => {
    const quiet = estimate(2, 600).jitter;
    const jumping = estimate(2, 600, (positions, frame) => {
      if (frame % 20 < 3) positions[7 * 3] += 300;
    }).jitter;
    expect(Math.abs(jumping - quiet) / quiet).toBeLessThan(0.1);
  });

  it('must measure only reliable joints, and forget on reset', () => {
    const level = estimate(3, 200);
    expect(level.frames).toBeGreaterThan(0);
    level.reset();
    expect(level.jitter).toBe(REFERENCE_JITTER);
    const none = new Uint8Array(SENSOR_JOINT_COUNT);
    for (let f = 0; f < 100; f++) level.update(new Float64Array(45).map(() => Math.random() * 1000), none, 1 / 30);
    expect(level.frames).toBe(0);
    expect(level.jitter).toBe(REFERENCE_JITTER);
  });
});
