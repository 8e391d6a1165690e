import { describe, expect, it } from 'vitest';
import { decayOffset, halfLifeToDamping } from '../../src/synthesis/inertialization';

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
});
