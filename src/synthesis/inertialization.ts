import { multiplyInverseSecondFlat, multiplyQuaternionsFlat, quaternionToScaledAxis, scaledAxisToQuaternion } from '../math/quaternionLog';

/**
 * Inertialization (motion-matching.md): at a switch of source, the difference between where
 * the output was heading and the new source is stored as an offset (and its velocity), then
 * decayed to zero by a critically damped spring of half-life h seconds. Output = new source +
 * offset, so there is no step in position and none in velocity. Pure functions on flat arrays.
 *
 * Rotation layout: quaternions [B×4] (x, y, z, w) and their offsets and offset velocities in
 * scaled angle-axis form [B×3] (radians, radians per second), indexed by the same bone.
 */

/**
 * Scratch of the rotation functions: [0..3] a quaternion, [4..6] a scaled axis. Float32 like
 * the pose buffers, so each intermediate is rounded as a pose value would be.
 */
const rotationScratch = new Float32Array(8);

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

/**
 * Offset and offset velocity of bone `bone` at a switch of its rotation's source, into
 * offsets[bone×3..] and velocities[bone×3..]:
 *   offset   = log((exp(ω_out·dt)·out(t−1)) · target⁻¹)
 *   velocity = ω_out − ω_target
 * where ω_out = log(out(t−1)·out(t−2)⁻¹)/dt (zero when `previousOutput` is null: one output
 * frame only) and ω_target = log(target·previousTarget⁻¹)/dt (zero when `previousTarget` is
 * null: the new source has no frame before this one). exp(offset)·target (applyOffset) is then
 * where the output was going, and it goes on at the output's angular velocity. dt in seconds.
 */
export function inertializeSwitch(
  output: ArrayLike<number>,
  previousOutput: ArrayLike<number> | null,
  target: ArrayLike<number>,
  previousTarget: ArrayLike<number> | null,
  bone: number,
  dt: number,
  offsets: Float32Array,
  velocities: Float32Array,
): void {
  const s = rotationScratch;
  const o = bone * 4;
  const v = bone * 3;
  // Where the output was going: the last output advanced by its own angular velocity.
  if (previousOutput) {
    multiplyInverseSecondFlat(output, o, previousOutput, o, s, 0);
    quaternionToScaledAxis(s, 0, s, 4);
  } else {
    s[4] = s[5] = s[6] = 0;
  }
  scaledAxisToQuaternion(s, 4, s, 0);
  multiplyQuaternionsFlat(s, 0, output, o, s, 0);
  multiplyInverseSecondFlat(s, 0, target, o, s, 0);
  quaternionToScaledAxis(s, 0, offsets, v);
  const fps = 1 / dt;
  for (let c = 0; c < 3; c++) velocities[v + c] = s[4 + c] * fps;
  if (previousTarget) {
    multiplyInverseSecondFlat(target, o, previousTarget, o, s, 0);
    quaternionToScaledAxis(s, 0, s, 4);
    for (let c = 0; c < 3; c++) velocities[v + c] -= s[4 + c] * fps;
  }
}

/** out[bone×4..] = exp(offsets[bone×3..]) · target[bone×4..]: the source with its decaying offset. */
export function applyOffset(offsets: ArrayLike<number>, target: ArrayLike<number>, bone: number, out: Float32Array): void {
  const s = rotationScratch;
  scaledAxisToQuaternion(offsets, bone * 3, s, 0);
  multiplyQuaternionsFlat(s, 0, target, bone * 4, out, bone * 4);
}
