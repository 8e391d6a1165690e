import { describe, expect, it } from 'vitest';
import { averageQuaternions } from '../../src/math/quaternionAverage';
import { axisAngle, gaussian, multiply, randomUnitQuaternion, rotationAngleDegrees, seededRandom } from './quaternionHelpers';

type Quat = [number, number, number, number];

/** Σ (q · q_i)², the quantity the average maximises (Markley et al. 2007). */
function alignment(q: ArrayLike<number>, samples: readonly Quat[]): number {
  let sum = 0;
  for (const s of samples) sum += (q[0] * s[0] + q[1] * s[1] + q[2] * s[2] + q[3] * s[3]) ** 2;
  return sum;
}

function normalise(q: number[]): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/**
 * Maximiser of Σ (q · q_i)² by search alone (no eigenvectors): the best of many random unit
 * quaternions, refined by a compass search on the sphere with a shrinking step.
 */
function bruteForceAverage(samples: readonly Quat[], random: () => number): Quat {
  let best = randomUnitQuaternion(random);
  let bestValue = alignment(best, samples);
  for (let i = 0; i < 4000; i++) {
    const candidate = randomUnitQuaternion(random);
    const value = alignment(candidate, samples);
    if (value > bestValue) [best, bestValue] = [candidate, value];
  }
  for (let step = 0.2; step > 1e-9; step /= 2) {
    let improved = true;
    while (improved) {
      improved = false;
      for (let axis = 0; axis < 4; axis++) {
        for (const direction of [-1, 1]) {
          const trial = [...best];
          trial[axis] += direction * step;
          const candidate = normalise(trial);
          const value = alignment(candidate, samples);
          if (value > bestValue) [best, bestValue, improved] = [candidate, value, true];
        }
      }
    }
  }
  return best;
}

/** A cluster of rotations around `centre`, each off by a random small rotation (σ radians per axis). */
function cluster(centre: Quat, count: number, sigma: number, random: () => number): Quat[] {
  return Array.from({ length: count }, () => {
    const axis: [number, number, number] = [gaussian(random), gaussian(random), gaussian(random)];
    const angle = Math.hypot(...axis) * sigma;
    return multiply(centre, axisAngle(axis, angle)) as Quat;
  });
}

function average(samples: readonly Quat[]): Float64Array {
  const out = new Float64Array(4);
  averageQuaternions(Float64Array.from(samples.flat()), 0, samples.length, 4, out, 0);
  return out;
}

describe('averageQuaternions', () => {
  it('must return a single input itself, in the w ≥ 0 hemisphere', () => {
    const q = normalise([0.3, -0.5, 0.1, -0.8]);
    const out = average([q]);
    expect(out[3]).toBeGreaterThanOrEqual(0);
    for (let i = 0; i < 4; i++) expect(out[i]).toBeCloseTo(-q[i], 12);
    const positive = average([normalise([0.3, -0.5, 0.1, 0.8])]);
    expect(positive[3]).toBeCloseTo(normalise([0.3, -0.5, 0.1, 0.8])[3], 12);
  });

  it('must give the same mean when some inputs are replaced by −q', () => {
    const random = seededRandom(3);
    const samples = cluster(normalise([0.2, 0.6, -0.3, 0.7]), 40, 0.3, random);
    const flipped = samples.map((q, i) => (i % 3 === 0 ? (q.map((c) => -c) as Quat) : q));
    // Flip the first one too: the start vector of the iteration is aligned with it.
    flipped[0] = samples[0].map((c) => -c) as Quat;
    const reference = average(samples);
    const withFlips = average(flipped);
    expect(rotationAngleDegrees(reference, 0, withFlips, 0)).toBeLessThan(1e-6);
    for (let i = 0; i < 4; i++) expect(withFlips[i]).toBeCloseTo(reference[i], 9);
  });

  it('must average a symmetric spread around a known rotation to that rotation', () => {
    const centre = normalise([-0.4, 0.1, 0.5, 0.75]);
    const samples: Quat[] = [];
    // Pairs ±angle about each of three axes: the spread is symmetric, so the mean is the centre.
    for (const axis of [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]] as const) {
      for (const angle of [0.2, 0.5, 0.9]) {
        samples.push(multiply(centre, axisAngle(axis, angle)) as Quat, multiply(centre, axisAngle(axis, -angle)) as Quat);
      }
    }
    const out = average(samples);
    expect(rotationAngleDegrees(out, 0, centre, 0)).toBeLessThan(1e-6);
  });

  it('must find the maximiser of Σ (q̄ · q_i)² for random clustered sets', () => {
    const random = seededRandom(17);
    for (let trial = 0; trial < 12; trial++) {
      const samples = cluster(randomUnitQuaternion(random), 5 + Math.floor(random() * 40), 0.05 + 0.4 * random(), random);
      // Random hemispheres, as quaternions come from a file.
      for (const q of samples) if (random() < 0.5) for (let i = 0; i < 4; i++) q[i] = -q[i];
      const out = average(samples);
      const brute = bruteForceAverage(samples, random);
      expect(Math.hypot(out[0], out[1], out[2], out[3])).toBeCloseTo(1, 12);
      expect(alignment(out, samples)).toBeGreaterThanOrEqual(alignment(brute, samples) - 1e-9);
      expect(rotationAngleDegrees(out, 0, brute, 0)).toBeLessThan(0.01);
    }
  });

  it('must read strided input at an offset, write at outOffset and leave the input unchanged', () => {
    const random = seededRandom(23);
    const samples = cluster(normalise([0.1, 0.2, 0.3, 0.9]), 10, 0.2, random);
    // Stride 7: each quaternion followed by three unrelated numbers, after a 5-number prefix.
    const strided = new Float32Array(5 + samples.length * 7).fill(9);
    samples.forEach((q, i) => strided.set(q, 5 + i * 7));
    const before = strided.slice();
    const out = new Float32Array(8).fill(-1);
    averageQuaternions(strided, 5, samples.length, 7, out, 2);
    expect(strided).toEqual(before);
    expect([out[0], out[1], out[6], out[7]]).toEqual([-1, -1, -1, -1]);
    expect(rotationAngleDegrees(out, 2, average(samples), 0)).toBeLessThan(1e-3);
  });

  it('must refuse an empty set', () => {
    expect(() => averageQuaternions([], 0, 0, 4, new Float64Array(4), 0)).toThrow(RangeError);
  });
});
