import { describe, expect, it } from 'vitest';
import { Quaternion } from 'three';
import {
  copyQuaternionsFlat,
  multiplyInverseFirstFlat,
  multiplyInverseSecondFlat,
  multiplyQuaternionsFlat,
  quaternionToScaledAxis,
  scaledAxisToQuaternion,
} from '../../src/math/quaternionLog';
import { axisAngle, randomUnitQuaternion, seededRandom } from './quaternionHelpers';

/** 1 − |a·b|: 0 for the same rotation (q and −q alike). */
function rotationGap(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return 1 - Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
}

describe('quaternionLog', () => {
  it('must give angle × axis for a rotation about a known axis, the same for q and −q', () => {
    const q = axisAngle([0, 0, 2], 1.2);
    const v = new Float64Array(3);
    quaternionToScaledAxis(q, 0, v, 0);
    expect([...v].map((c) => Number(c.toFixed(12)))).toEqual([0, 0, 1.2]);
    const w = new Float64Array(3);
    quaternionToScaledAxis(q.map((c) => -c), 0, w, 0);
    for (let c = 0; c < 3; c++) expect(w[c]).toBeCloseTo(v[c], 12);
  });

  it('must take the shortest arc: no rotation vector is longer than π', () => {
    const random = seededRandom(7);
    const v = new Float64Array(3);
    for (let i = 0; i < 200; i++) {
      quaternionToScaledAxis(randomUnitQuaternion(random), 0, v, 0);
      expect(Math.hypot(v[0], v[1], v[2])).toBeLessThanOrEqual(Math.PI + 1e-12);
    }
  });

  it('must return the same rotation after log then exp, small angles included', () => {
    const random = seededRandom(11);
    const v = new Float64Array(3);
    const back = new Float64Array(4);
    const inputs = Array.from({ length: 200 }, () => randomUnitQuaternion(random));
    inputs.push(axisAngle([1, 2, 3], 1e-10), [0, 0, 0, 1], axisAngle([0, 1, 0], Math.PI - 1e-6));
    for (const q of inputs) {
      quaternionToScaledAxis(q, 0, v, 0);
      scaledAxisToQuaternion(v, 0, back, 0);
      expect(Math.hypot(back[0], back[1], back[2], back[3])).toBeCloseTo(1, 12);
      expect(rotationGap(back, q)).toBeLessThan(1e-12);
    }
  });

  it('must read and write at the given offsets and leave the rest of the arrays alone', () => {
    const q = Float32Array.from([9, 9, ...axisAngle([1, 0, 0], 0.5)]);
    const v = new Float32Array(5).fill(7);
    quaternionToScaledAxis(q, 2, v, 1);
    expect(v[0]).toBe(7);
    expect(v[4]).toBe(7);
    expect(v[1]).toBeCloseTo(0.5, 6);
    expect([q[0], q[1]]).toEqual([9, 9]);
  });

  it('must multiply as three.js does, with either factor inverted, also when out aliases an input', () => {
    const random = seededRandom(3);
    for (let i = 0; i < 50; i++) {
      const a = randomUnitQuaternion(random);
      const b = randomUnitQuaternion(random);
      const qa = new Quaternion(...a);
      const qb = new Quaternion(...b);
      const cases: [typeof multiplyQuaternionsFlat, Quaternion][] = [
        [multiplyQuaternionsFlat, qa.clone().multiply(qb)],
        [multiplyInverseFirstFlat, qa.clone().invert().multiply(qb)],
        [multiplyInverseSecondFlat, qa.clone().multiply(qb.clone().invert())],
      ];
      for (const [product, expected] of cases) {
        const out = new Float64Array(4);
        product(a, 0, b, 0, out, 0);
        const aliased = Float64Array.from(a);
        product(aliased, 0, b, 0, aliased, 0);
        for (const result of [out, aliased]) {
          expect(result[0]).toBeCloseTo(expected.x, 12);
          expect(result[1]).toBeCloseTo(expected.y, 12);
          expect(result[2]).toBeCloseTo(expected.z, 12);
          expect(result[3]).toBeCloseTo(expected.w, 12);
        }
      }
    }
  });

  it('must copy whole quaternions between offsets and touch nothing else', () => {
    const from = Float32Array.from({ length: 12 }, (_, i) => i);
    const to = new Float64Array(10).fill(-1);
    copyQuaternionsFlat(from, 4, to, 1, 2);
    expect([...to]).toEqual([-1, 4, 5, 6, 7, 8, 9, 10, 11, -1]);
  });
});
