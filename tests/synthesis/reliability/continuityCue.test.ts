import { describe, expect, it } from 'vitest';
import { BONE_COUNT } from '../../../src/skeleton/canonicalSkeleton';
import { continuityCue } from '../../../src/synthesis/reliability/continuityCue';

describe('continuityCue', () => {
  it('must measure the swing speed and acceleration of a bone against margin × the database limit', () => {
    const limits = new Float32Array(BONE_COUNT * 4);
    limits[7 * 4] = 2; // p99.9 speed of bone 7, rad/s
    limits[7 * 4 + 1] = 20; // p99.9 acceleration, rad/s²
    const settings = { limits, speedMargin: 3, accelerationMargin: 2, speedFloor: new Float32Array(BONE_COUNT).fill(1), accelerationFloor: new Float32Array(BONE_COUNT).fill(1), limitScale: new Float32Array(BONE_COUNT).fill(1) };
    const valid = new Uint8Array(BONE_COUNT);
    valid[7] = 1;
    const previous = new Float32Array(BONE_COUNT * 3);
    const current = new Float32Array(BONE_COUNT * 3);
    const omega = new Float32Array(BONE_COUNT * 3);
    const omegaValid = new Uint8Array(BONE_COUNT);
    const speed = new Float32Array(BONE_COUNT);
    const acceleration = new Float32Array(BONE_COUNT);
    const dt = 0.1;
    const angles = [0, 0.3, 0.6, 1.5];
    for (let step = 1; step < angles.length; step++) {
      previous.set([Math.cos(angles[step - 1]), Math.sin(angles[step - 1]), 0], 21);
      current.set([Math.cos(angles[step]), Math.sin(angles[step]), 0], 21);
      continuityCue(current, valid, previous, valid, omega, omegaValid, dt, settings, speed, acceleration);
      const expectedSpeed = (angles[step] - angles[step - 1]) / dt;
      expect(speed[7]).toBeCloseTo(expectedSpeed / 6, 4);
      if (step === 2) expect(acceleration[7]).toBeCloseTo(0, 4);
      if (step === 3) expect(acceleration[7]).toBeCloseTo((9 - 3) / dt / 40, 3);
    }
    expect(speed[8]).toBe(0);
  });

  it('must widen the limits of a bone by its limit scale (a tracker that puts its joints closer together)', () => {
    const limits = new Float32Array(BONE_COUNT * 4);
    limits[4 * 4] = 2;
    limits[4 * 4 + 1] = 20;
    const limitScale = new Float32Array(BONE_COUNT).fill(1);
    limitScale[4] = 1.5;
    const settings = { limits, speedMargin: 3, accelerationMargin: 2, speedFloor: new Float32Array(BONE_COUNT), accelerationFloor: new Float32Array(BONE_COUNT), limitScale };
    const valid = new Uint8Array(BONE_COUNT).fill(1);
    const previous = new Float32Array(BONE_COUNT * 3);
    const current = new Float32Array(BONE_COUNT * 3);
    previous.set([1, 0, 0], 12);
    current.set([Math.cos(0.9), Math.sin(0.9), 0], 12);
    const speed = new Float32Array(BONE_COUNT);
    continuityCue(current, valid, previous, valid, new Float32Array(BONE_COUNT * 3), new Uint8Array(BONE_COUNT), 0.1, settings, speed, new Float32Array(BONE_COUNT));
    // 9 rad/s against 3 × 2 × 1.5 rad/s.
    expect(speed[4]).toBeCloseTo(1, 4);
  });
});
