/**
 * Conversion between sensor space (skeleton-recording v1: millimetres, y up, z = distance from
 * the sensor, x to the sensor's right as seen from behind it; a person facing the sensor faces
 * −z and has their left at +x) and canonical world space (metres, y up, facing +z, left +x).
 *
 * The two differ by the mirror z → −z (sensor space is left-handed for the person), and by
 * units. A rotation R becomes M·R·M with M = diag(1, 1, −1), which for a quaternion is
 * (x, y, z, w) → (−x, −y, z, w). Applying either conversion twice gives back the input.
 */
export const MM_PER_METRE = 1000;

/** Sensor-space position (mm) → canonical position (m). `out` may alias `input`. */
export function sensorToCanonicalPosition(input: ArrayLike<number>, inputOffset: number, out: Float32Array | Float64Array, outOffset: number): void {
  const x = input[inputOffset];
  const y = input[inputOffset + 1];
  const z = input[inputOffset + 2];
  out[outOffset] = x / MM_PER_METRE;
  out[outOffset + 1] = y / MM_PER_METRE;
  out[outOffset + 2] = -z / MM_PER_METRE;
}

/** Canonical position (m) → sensor-space position (mm). `out` may alias `input`. */
export function canonicalToSensorPosition(input: ArrayLike<number>, inputOffset: number, out: Float32Array | Float64Array, outOffset: number): void {
  const x = input[inputOffset];
  const y = input[inputOffset + 1];
  const z = input[inputOffset + 2];
  out[outOffset] = x * MM_PER_METRE;
  out[outOffset + 1] = y * MM_PER_METRE;
  out[outOffset + 2] = -z * MM_PER_METRE;
}

/** Mirrors a quaternion between sensor and canonical space (the map is its own inverse). */
export function mirrorQuaternionZ(input: ArrayLike<number>, inputOffset: number, out: Float32Array | Float64Array, outOffset: number): void {
  const x = input[inputOffset];
  const y = input[inputOffset + 1];
  const z = input[inputOffset + 2];
  const w = input[inputOffset + 3];
  out[outOffset] = -x;
  out[outOffset + 1] = -y;
  out[outOffset + 2] = z;
  out[outOffset + 3] = w;
}
