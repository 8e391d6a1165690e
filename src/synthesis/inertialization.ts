/**
 * Inertialization (motion-matching.md): at a switch of source, the difference between where
 * the output was heading and the new source is stored as an offset (and its velocity), then
 * decayed to zero by a critically damped spring of half-life h seconds. Output = new source +
 * offset, so there is no step in position and none in velocity. Pure functions on flat arrays.
 */

/** Damping of the critically damped spring for half-life h (seconds): y = (4·ln 2 / h) / 2. */
export function halfLifeToDamping(halfLife: number): number {
  return (4 * Math.LN2) / Math.max(halfLife, 1e-5) / 2;
}

/**
 * One step of the decaying offset for `count` components at x[offset..], v[offset..].
 * x ← e^(−y·dt)·(x + j1·dt), v ← e^(−y·dt)·(v − j1·y·dt), j1 = v + y·x.
 */
export function decayOffset(x: Float32Array | Float64Array, v: Float32Array | Float64Array, offset: number, count: number, halfLife: number, dt: number): void {
  const y = halfLifeToDamping(halfLife);
  const decay = Math.exp(-y * dt);
  for (let i = offset; i < offset + count; i++) {
    const j1 = v[i] + y * x[i];
    x[i] = decay * (x[i] + j1 * dt);
    v[i] = decay * (v[i] - j1 * y * dt);
  }
}
