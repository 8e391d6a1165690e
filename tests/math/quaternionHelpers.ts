/**
 * Helpers shared by the math, motion and database tests: a seeded random source (so every
 * run sees the same "random" inputs and a failure can be reproduced) and quaternion
 * comparisons that treat q and −q as the same rotation.
 */

/** Deterministic uniform random numbers in [0, 1) (mulberry32). */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Standard normal sample (Box–Muller) from a uniform source. */
export function gaussian(random: () => number): number {
  const u = Math.max(random(), 1e-12);
  return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * random());
}

/** Uniformly distributed unit quaternion [x, y, z, w] (normalised 4D Gaussian). */
export function randomUnitQuaternion(random: () => number): [number, number, number, number] {
  const q = [gaussian(random), gaussian(random), gaussian(random), gaussian(random)];
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

/** Quaternion [x, y, z, w] of a rotation by `angle` radians about the (not necessarily unit) axis. */
export function axisAngle(axis: readonly [number, number, number], angle: number): [number, number, number, number] {
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  const s = Math.sin(angle / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** Hamilton product a·b of [x, y, z, w] quaternions. */
export function multiply(a: ArrayLike<number>, b: ArrayLike<number>): [number, number, number, number] {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

/**
 * Angle in degrees of the rotation that takes a to b (q and −q are the same rotation).
 * Uses atan2 of the difference and the sum rather than acos of the dot product, which loses
 * all precision for the tiny angles the codec tests measure.
 */
export function rotationAngleDegrees(a: ArrayLike<number>, aOffset: number, b: ArrayLike<number>, bOffset: number): number {
  const dot = a[aOffset] * b[bOffset] + a[aOffset + 1] * b[bOffset + 1] + a[aOffset + 2] * b[bOffset + 2] + a[aOffset + 3] * b[bOffset + 3];
  const sign = dot < 0 ? -1 : 1;
  let difference = 0;
  let sum = 0;
  for (let i = 0; i < 4; i++) {
    difference += (a[aOffset + i] - sign * b[bOffset + i]) ** 2;
    sum += (a[aOffset + i] + sign * b[bOffset + i]) ** 2;
  }
  // Half the angle between the two unit 4-vectors is the quaternion half-angle: θ = 4·atan(|a−b| / |a+b|).
  return ((4 * Math.atan2(Math.sqrt(difference), Math.sqrt(sum))) * 180) / Math.PI;
}
