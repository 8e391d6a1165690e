import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { canonicalToSensorPosition, mirrorQuaternionZ, MM_PER_METRE, sensorToCanonicalPosition } from '../../src/skeleton/sensorSpace';
import { randomUnitQuaternion, seededRandom } from '../math/quaternionHelpers';

describe('sensorSpace', () => {
  it('must convert millimetres to metres and mirror z', () => {
    const out = new Float64Array(3);
    sensorToCanonicalPosition([120, 1500, 2500], 0, out, 0);
    expect([...out]).toEqual([0.12, 1.5, -2.5]);
    canonicalToSensorPosition([0.12, 1.5, -2.5], 0, out, 0);
    expect([...out]).toEqual([120, 1500, 2500]);
    expect(MM_PER_METRE).toBe(1000);
  });

  it('must round trip positions both ways, at offsets and in place', () => {
    const random = seededRandom(7);
    const input = Float64Array.from({ length: 15 * 3 }, () => (random() - 0.5) * 6000);
    const before = input.slice();
    const canonical = new Float64Array(input.length);
    const back = new Float64Array(input.length);
    for (let j = 0; j < 15; j++) {
      sensorToCanonicalPosition(input, j * 3, canonical, j * 3);
      canonicalToSensorPosition(canonical, j * 3, back, j * 3);
    }
    for (let i = 0; i < input.length; i++) expect(back[i]).toBeCloseTo(input[i], 9);
    expect(input).toEqual(before);
    // `out` may alias `input`.
    const inPlace = input.slice();
    for (let j = 0; j < 15; j++) sensorToCanonicalPosition(inPlace, j * 3, inPlace, j * 3);
    expect(inPlace).toEqual(canonical);
    for (let j = 0; j < 15; j++) canonicalToSensorPosition(inPlace, j * 3, inPlace, j * 3);
    for (let i = 0; i < input.length; i++) expect(inPlace[i]).toBeCloseTo(input[i], 9);
  });

  it('must be its own inverse for quaternions', () => {
    const random = seededRandom(11);
    for (let i = 0; i < 100; i++) {
      const q = randomUnitQuaternion(random);
      const once = new Float64Array(4);
      const twice = new Float64Array(4);
      mirrorQuaternionZ(q, 0, once, 0);
      mirrorQuaternionZ(once, 0, twice, 0);
      expect([...twice]).toEqual(q);
    }
  });

  it('must rotate a mirrored vector as M·R·M: mirror(R)·(M·v) = M·(R·v)', () => {
    const random = seededRandom(13);
    const mirrored = new Float64Array(4);
    for (let i = 0; i < 200; i++) {
      const q = randomUnitQuaternion(random);
      const v = new Vector3(random() - 0.5, random() - 0.5, random() - 0.5);
      mirrorQuaternionZ(q, 0, mirrored, 0);
      const canonicalRotated = v.clone().applyQuaternion(new Quaternion(...q));
      const sensorRotated = new Vector3(v.x, v.y, -v.z).applyQuaternion(new Quaternion(mirrored[0], mirrored[1], mirrored[2], mirrored[3]));
      expect(sensorRotated.x).toBeCloseTo(canonicalRotated.x, 9);
      expect(sensorRotated.y).toBeCloseTo(canonicalRotated.y, 9);
      expect(sensorRotated.z).toBeCloseTo(-canonicalRotated.z, 9);
    }
  });

  it('must keep the sense of left and right: a person facing the sensor has the left hand at larger x', () => {
    // Canonical: facing +z with the left hand at +x. Sensor: facing the sensor means facing −z.
    const forward = new Float64Array(3);
    const left = new Float64Array(3);
    canonicalToSensorPosition([0, 0, 1], 0, forward, 0);
    canonicalToSensorPosition([1, 0, 0], 0, left, 0);
    expect(forward[2]).toBeLessThan(0);
    expect(left[0]).toBeGreaterThan(0);
  });
});
