import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { headingOf, removeHeading, rotateFloorVector } from '../../src/math/heading';
import { axisAngle, multiply, randomUnitQuaternion, rotationAngleDegrees, seededRandom } from './quaternionHelpers';

describe('heading', () => {
  it('must read the yaw of a rotation about +y, 0 facing +z', () => {
    for (const angle of [0, 0.3, -1.2, 2.5, -3]) expect(headingOf(axisAngle([0, 1, 0], angle))).toBeCloseTo(angle, 9);
    // A lean forward (about x) does not change the heading.
    expect(headingOf(multiply(axisAngle([0, 1, 0], 0.7), axisAngle([1, 0, 0], 0.4)))).toBeCloseTo(0.7, 9);
  });

  it('must remove the heading: Ry(−h)·q has heading 0 and keeps the rest of the rotation', () => {
    const random = seededRandom(5);
    for (let i = 0; i < 100; i++) {
      const q = randomUnitQuaternion(random);
      const before = [...q];
      const heading = headingOf(q);
      const out = new Float64Array(4);
      removeHeading(q, 0, heading, out, 0);
      expect(q).toEqual(before);
      // Skip rotations whose forward axis is nearly vertical: their heading is not defined.
      const forward = new Vector3(0, 0, 1).applyQuaternion(new Quaternion(...q));
      if (Math.hypot(forward.x, forward.z) < 1e-3) continue;
      expect(headingOf(out)).toBeCloseTo(0, 9);
      expect(rotationAngleDegrees(multiply(axisAngle([0, 1, 0], heading), out), 0, q, 0)).toBeLessThan(1e-6);
    }
  });

  it('must work in place', () => {
    const q = Float64Array.from(multiply(axisAngle([0, 1, 0], 1.1), axisAngle([0, 0, 1], 0.2)));
    removeHeading(q, 0, headingOf(q), q, 0);
    expect(rotationAngleDegrees(q, 0, axisAngle([0, 0, 1], 0.2), 0)).toBeLessThan(1e-6);
  });

  it('must rotate a floor vector by −heading into the body frame', () => {
    const out = new Float64Array(2);
    // A body facing +x (heading +90°) sees a point at +x straight ahead (+z).
    rotateFloorVector(1, 0, Math.PI / 2, out, 0);
    expect(out[0]).toBeCloseTo(0, 12);
    expect(out[1]).toBeCloseTo(1, 12);
    const forward = new Vector3(0, 0, 2).applyAxisAngle(new Vector3(0, 1, 0), 0.8);
    rotateFloorVector(forward.x, forward.z, 0.8, out, 0);
    expect(out[0]).toBeCloseTo(0, 12);
    expect(out[1]).toBeCloseTo(2, 12);
  });
});
