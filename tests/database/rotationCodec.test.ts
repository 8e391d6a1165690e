import { describe, expect, it } from 'vitest';
import { decodeRotation, encodeRotation, ROTATION_BYTES } from '../../src/database/rotationCodec';
import { axisAngle, gaussian, randomUnitQuaternion, rotationAngleDegrees, seededRandom } from '../math/quaternionHelpers';

/**
 * Worst-case angle of the codec (docs/segments-format.md): each kept component is off by at most
 * half a step ε = √2 / 4095 / 2; the error of the 4-vector is at most 2√3·ε once the dropped
 * component is recomputed, and the rotation angle is twice the 4-vector angle: 4√3·ε rad.
 */
const BOUND_DEGREES = ((4 * Math.sqrt(3) * (Math.SQRT2 / 4095 / 2)) * 180) / Math.PI;

function roundTripError(q: ArrayLike<number>): number {
  const bytes = new Uint8Array(ROTATION_BYTES);
  const decoded = new Float64Array(4);
  encodeRotation(q, 0, bytes, 0);
  decodeRotation(bytes, 0, decoded, 0);
  return rotationAngleDegrees(q, 0, decoded, 0);
}

describe('rotationCodec', () => {
  it('must keep random unit quaternions within 0.1° (and within the derived bound)', () => {
    const random = seededRandom(41);
    let worst = 0;
    for (let i = 0; i < 200_000; i++) worst = Math.max(worst, roundTripError(randomUnitQuaternion(random)));
    console.info(`rotationCodec: worst round-trip error over 200,000 random rotations ${worst.toFixed(4)}° (bound ${BOUND_DEGREES.toFixed(4)}°)`);
    expect(BOUND_DEGREES).toBeLessThan(0.07);
    expect(worst).toBeLessThan(BOUND_DEGREES);
    expect(worst).toBeLessThan(0.1);
  });

  it('must keep near-identity rotations within 0.1°', () => {
    const random = seededRandom(43);
    let worst = 0;
    for (let i = 0; i < 50_000; i++) {
      // Angles from 1e-4° to 2°, the size of a frame-to-frame change of a slow joint.
      const angle = (10 ** (-4 + 4.3 * random()) * Math.PI) / 180;
      const q = axisAngle([gaussian(random), gaussian(random), gaussian(random)], angle);
      if (random() < 0.5) for (let c = 0; c < 4; c++) q[c] = -q[c];
      worst = Math.max(worst, roundTripError(q));
    }
    console.info(`rotationCodec: worst round-trip error over 50,000 near-identity rotations ${worst.toFixed(4)}°`);
    expect(worst).toBeLessThan(0.1);
    // 0 is not one of the 4096 levels (it falls between codes 2047 and 2048), so even the
    // identity comes back half a step off in each kept component: about 0.034°, inside the bound.
    expect(roundTripError([0, 0, 0, 1])).toBeLessThan(BOUND_DEGREES);
  });

  it('must handle the corners where two or four components tie for largest', () => {
    const h = 0.5;
    const s = Math.SQRT1_2;
    for (const q of [[h, h, h, h], [-h, h, -h, h], [s, s, 0, 0], [0, -s, 0, s], [1, 0, 0, 0], [0, 0, -1, 0]]) {
      expect(roundTripError(q)).toBeLessThan(0.1);
    }
  });

  it('must decode q and −q to the same rotation', () => {
    const random = seededRandom(47);
    const a = new Uint8Array(ROTATION_BYTES);
    const b = new Uint8Array(ROTATION_BYTES);
    const qa = new Float64Array(4);
    const qb = new Float64Array(4);
    for (let i = 0; i < 1000; i++) {
      const q = randomUnitQuaternion(random);
      encodeRotation(q, 0, a, 0);
      encodeRotation(q.map((c) => -c), 0, b, 0);
      expect(b).toEqual(a);
      decodeRotation(a, 0, qa, 0);
      decodeRotation(b, 0, qb, 0);
      expect(rotationAngleDegrees(qa, 0, qb, 0)).toBe(0);
    }
  });

  it('must decode to unit length, normalise a slightly off input, and leave the input unchanged', () => {
    const random = seededRandom(53);
    const bytes = new Uint8Array(ROTATION_BYTES * 3);
    const out = new Float32Array(4 * 3);
    for (let i = 0; i < 1000; i++) {
      const q = randomUnitQuaternion(random);
      const scaled = q.map((c) => c * 1.001);
      const before = [...scaled];
      encodeRotation(scaled, 0, bytes, ROTATION_BYTES);
      expect(scaled).toEqual(before);
      decodeRotation(bytes, ROTATION_BYTES, out, 4);
      expect(Math.hypot(out[4], out[5], out[6], out[7])).toBeCloseTo(1, 6);
      expect(rotationAngleDegrees(out, 4, q, 0)).toBeLessThan(0.1);
    }
    // Only the addressed 5 bytes and 4 floats were written.
    expect([...bytes.subarray(0, 5), ...bytes.subarray(10)]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect([...out.subarray(0, 4), ...out.subarray(8)]).toEqual([0, 0, 0, 0, 0, 0, 0, 0]);
  });

  it('must store the dropped component index in the top two bits', () => {
    const bytes = new Uint8Array(ROTATION_BYTES);
    for (let index = 0; index < 4; index++) {
      const q = [0.1, 0.1, 0.1, 0.1];
      q[index] = 0.9;
      encodeRotation(q, 0, bytes, 0);
      expect(bytes[4] >>> 6).toBe(index);
      // Bits 36–37 are unused and stay zero.
      expect(bytes[4] & 0x30).toBe(0);
    }
  });
});
