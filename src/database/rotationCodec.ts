/**
 * Rotations packed in 5 bytes ("smallest three", 12 bits per component).
 *
 * A unit quaternion is stored as the index of its largest-magnitude component (2 bits) and the
 * other three components, sign-flipped so the dropped one is positive, each in
 * [−1/√2, 1/√2] quantised to 12 bits. The dropped component is sqrt(1 − a² − b² − c²).
 *
 * Bit layout of the 40-bit little-endian word: bits 0–11 a, 12–23 b, 24–35 c, 36–37 unused,
 * 38–39 index of the dropped component. A component is off by at most half a step,
 * √2 / 4095 / 2 ≈ 1.73e-4, so the stored rotation is within about 0.08° of the input
 * (docs/segments-format.md derives the bound); `npm run build:segments` prints the largest
 * error measured over the whole database, and tests/database checks it stays under 0.1°.
 */
export const ROTATION_BYTES = 5;

const LEVELS = 4095;
const RANGE = Math.SQRT1_2;

function quantise(value: number): number {
  const u = Math.round(((value / RANGE + 1) / 2) * LEVELS);
  return u < 0 ? 0 : u > LEVELS ? LEVELS : u;
}

function dequantise(u: number): number {
  return ((u / LEVELS) * 2 - 1) * RANGE;
}

/** Packs the unit quaternion q[offset..offset+3] (x,y,z,w) into out[outOffset..outOffset+4]. */
export function encodeRotation(q: ArrayLike<number>, offset: number, out: Uint8Array, outOffset: number): void {
  let largest = 0;
  let largestMagnitude = -1;
  for (let i = 0; i < 4; i++) {
    const magnitude = Math.abs(q[offset + i]);
    if (magnitude > largestMagnitude) {
      largestMagnitude = magnitude;
      largest = i;
    }
  }
  const norm = Math.hypot(q[offset], q[offset + 1], q[offset + 2], q[offset + 3]) || 1;
  const sign = q[offset + largest] < 0 ? -1 / norm : 1 / norm;
  const kept = [0, 0, 0];
  for (let i = 0, k = 0; i < 4; i++) if (i !== largest) kept[k++] = quantise(q[offset + i] * sign);
  const low = (kept[0] | (kept[1] << 12) | ((kept[2] & 0xff) << 24)) >>> 0;
  out[outOffset] = low & 0xff;
  out[outOffset + 1] = (low >>> 8) & 0xff;
  out[outOffset + 2] = (low >>> 16) & 0xff;
  out[outOffset + 3] = (low >>> 24) & 0xff;
  out[outOffset + 4] = (kept[2] >>> 8) | (largest << 6);
}

/** Unpacks 5 bytes at bytes[offset] into out[outOffset..outOffset+3] (x,y,z,w, unit length). */
export function decodeRotation(bytes: Uint8Array, offset: number, out: Float32Array | Float64Array, outOffset: number): void {
  const b4 = bytes[offset + 4];
  const low = (bytes[offset] | (bytes[offset + 1] << 8) | (bytes[offset + 2] << 16) | (bytes[offset + 3] << 24)) >>> 0;
  const a = dequantise(low & 0xfff);
  const b = dequantise((low >>> 12) & 0xfff);
  const c = dequantise((low >>> 24) | ((b4 & 0x0f) << 8));
  const largest = b4 >>> 6;
  const dropped = Math.sqrt(Math.max(0, 1 - a * a - b * b - c * c));
  // Renormalise: quantisation leaves |(a, b, c)| slightly off, and a unit quaternion is expected.
  const norm = 1 / Math.sqrt(a * a + b * b + c * c + dropped * dropped);
  let k = 0;
  for (let i = 0; i < 4; i++) {
    out[outOffset + i] = (i === largest ? dropped : k === 0 ? a : k === 1 ? b : c) * norm;
    if (i !== largest) k++;
  }
}
