import { describe, expect, it } from 'vitest';
import { applyOffset, decayOffset, halfLifeToDamping, inertializeSwitch } from '../../src/synthesis/inertialization';
import { multiplyQuaternionsFlat } from '../../src/math/quaternionLog';
import { axisAngle } from '../math/quaternionHelpers';

/** Bone 1 of a two-bone [2×4] rotation buffer holding q (bone 0 is the identity). */
function onBone1(q: readonly number[]): Float32Array {
  return Float32Array.of(0, 0, 0, 1, ...q);
}

/** |dot| of the quaternions of bone 1: 1 when they are the same rotation. */
function sameRotation(a: Float32Array, b: Float32Array): number {
  return Math.abs(a[4] * b[4] + a[5] * b[5] + a[6] * b[6] + a[7] * b[7]);
}

describe('inertialization', () => {
  it('must decay an offset with no velocity to zero without overshoot', () => {
    const x = Float64Array.of(1, -2, 0.5);
    const v = new Float64Array(3);
    let previous = Array.from(x);
    for (let i = 0; i < 60; i++) {
      decayOffset(x, v, 0, 3, 0.1, 1 / 30);
      for (let c = 0; c < 3; c++) {
        expect(Math.abs(x[c])).toBeLessThanOrEqual(Math.abs(previous[c]) + 1e-12);
        expect(Math.sign(x[c]) === Math.sign(previous[c]) || x[c] === 0).toBe(true);
      }
      previous = Array.from(x);
    }
    for (let c = 0; c < 3; c++) expect(Math.abs(x[c])).toBeLessThan(1e-3);
  });

  it('must match the closed form of the critically damped spring', () => {
    const h = 0.2;
    const y = halfLifeToDamping(h);
    const x0 = 0.7;
    const v0 = -1.3;
    const x = Float64Array.of(x0);
    const v = Float64Array.of(v0);
    const dt = 1 / 60;
    for (let i = 0; i < 30; i++) decayOffset(x, v, 0, 1, h, dt);
    const t = 30 * dt;
    const j1 = v0 + y * x0;
    expect(x[0]).toBeCloseTo(Math.exp(-y * t) * (x0 + j1 * t), 10);
    expect(v[0]).toBeCloseTo(Math.exp(-y * t) * (v0 - j1 * y * t), 10);
  });

  it('must only touch the components it is given', () => {
    const x = Float64Array.of(1, 1, 1, 1);
    const v = new Float64Array(4);
    decayOffset(x, v, 1, 2, 0.1, 1 / 30);
    expect(x[0]).toBe(1);
    expect(x[3]).toBe(1);
    expect(x[1]).toBeLessThan(1);
  });

  it('must continue the output where it was going at a switch of source: no step in rotation', () => {
    // The output turned by ω·dt about one axis over its last frame; the new source is elsewhere.
    const dt = 1 / 30;
    const previousOutput = onBone1(axisAngle([0, 1, 0], 0.2));
    const step = axisAngle([0.6, 0.8, 0], 0.05);
    const output = new Float32Array(8);
    multiplyQuaternionsFlat(step, 0, previousOutput, 4, output, 4);
    output[3] = 1;
    const target = onBone1(axisAngle([0, 0, 1], 1.1));
    const previousTarget = onBone1(axisAngle([0, 0, 1], 1.0));
    const offsets = new Float32Array(6);
    const velocities = new Float32Array(6);
    inertializeSwitch(output, previousOutput, target, previousTarget, 1, dt, offsets, velocities);
    const next = new Float32Array(8);
    applyOffset(offsets, target, 1, next);
    // exp(offset)·target = exp(ω·dt)·out(t−1): the last output advanced by its own step.
    const expected = new Float32Array(8);
    multiplyQuaternionsFlat(step, 0, output, 4, expected, 4);
    expect(sameRotation(next, expected)).toBeCloseTo(1, 6);
  });

  it('must store the difference of the angular velocities at a switch, so the output keeps its own', () => {
    // About one axis rotations commute: offset = out(t−1) + ω_out·dt − target, velocity = ω_out − ω_target.
    const dt = 1 / 30;
    const output = onBone1(axisAngle([0, 1, 0], 0.3));
    const previousOutput = onBone1(axisAngle([0, 1, 0], 0.25));
    const target = onBone1(axisAngle([0, 1, 0], -0.4));
    const previousTarget = onBone1(axisAngle([0, 1, 0], -0.42));
    const offsets = new Float32Array(6);
    const velocities = new Float32Array(6);
    inertializeSwitch(output, previousOutput, target, previousTarget, 1, dt, offsets, velocities);
    expect(offsets[4]).toBeCloseTo(0.3 + 0.05 + 0.4, 5);
    expect(velocities[4]).toBeCloseTo(0.05 / dt - 0.02 / dt, 3);
    for (const c of [3, 5]) {
      expect(offsets[c]).toBeCloseTo(0, 6);
      expect(velocities[c]).toBeCloseTo(0, 4);
    }
  });

  it('must take no angular velocity from an output with one frame or a source with none before', () => {
    const output = onBone1(axisAngle([1, 0, 0], 0.3));
    const target = onBone1(axisAngle([1, 0, 0], 0.1));
    const offsets = new Float32Array(6);
    const velocities = new Float32Array(6).fill(9);
    inertializeSwitch(output, null, target, null, 1, 1 / 30, offsets, velocities);
    expect(offsets[3]).toBeCloseTo(0.2, 6);
    expect([...velocities.subarray(3)]).toEqual([0, 0, 0]);
  });

  it('must only write the bone it is given and not modify its inputs', () => {
    const output = onBone1(axisAngle([0, 1, 0], 0.3));
    const previousOutput = onBone1(axisAngle([0, 1, 0], 0.2));
    const target = onBone1(axisAngle([1, 0, 0], 0.5));
    const previousTarget = onBone1(axisAngle([1, 0, 0], 0.45));
    const inputs = [output, previousOutput, target, previousTarget].map((a) => a.slice());
    const offsets = new Float32Array(6).fill(7);
    const velocities = new Float32Array(6).fill(7);
    inertializeSwitch(output, previousOutput, target, previousTarget, 1, 1 / 30, offsets, velocities);
    expect([...offsets.subarray(0, 3)]).toEqual([7, 7, 7]);
    expect([...velocities.subarray(0, 3)]).toEqual([7, 7, 7]);
    [output, previousOutput, target, previousTarget].forEach((a, i) => expect(a).toEqual(inputs[i]));
    const out = new Float32Array(8).fill(5);
    applyOffset(offsets, target, 1, out);
    expect([...out.subarray(0, 4)]).toEqual([5, 5, 5, 5]);
  });

  it('must give the source itself for a zero offset', () => {
    const target = onBone1(axisAngle([0.3, 0.4, 0.5], 0.8));
    const out = new Float32Array(8);
    applyOffset(new Float32Array(6), target, 1, out);
    expect(out.subarray(4)).toEqual(target.subarray(4));
  });

  it('must bring a switch offset with no relative velocity to (1 + 2·ln 2)/4 of itself in one half-life', () => {
    // The critically damped spring with y = 2·ln 2 / h: x(t) = e^(−y·t)·(1 + y·t)·x0 for v0 = 0,
    // so a still offset is 0.60 of itself after h (not half: the envelope e^(−y·t) quarters) and 2.6% after 4·h.
    const h = 0.1;
    const dt = 1 / 300;
    const output = onBone1(axisAngle([0, 1, 0], 0.5));
    const previousOutput = onBone1(axisAngle([0, 1, 0], 0.49));
    const target = onBone1(axisAngle([0, 1, 0], 0.1));
    const previousTarget = onBone1(axisAngle([0, 1, 0], 0.09));
    const offsets = new Float32Array(6);
    const velocities = new Float32Array(6);
    inertializeSwitch(output, previousOutput, target, previousTarget, 1, dt, offsets, velocities);
    const start = offsets[4];
    expect(velocities[4]).toBeCloseTo(0, 2);
    for (let i = 0; i < Math.round(h / dt); i++) decayOffset(offsets, velocities, 3, 3, h, dt);
    expect(offsets[4] / start).toBeCloseTo((1 + 2 * Math.LN2) / 4, 3);
    for (let i = 0; i < Math.round((3 * h) / dt); i++) decayOffset(offsets, velocities, 3, 3, h, dt);
    expect(offsets[4] / start).toBeCloseTo((1 + 8 * Math.LN2) / 256, 3);
  });
});
