/**
 * Quaternion ↔ scaled angle-axis (rotation vector, radians × unit axis), for inertialization
 * offsets and angular velocities. log picks the shortest arc (q and −q give the same vector).
 */

/** Writes the rotation vector of q (x,y,z,w at qOffset) into out[outOffset..+2]. */
export function quaternionToScaledAxis(q: ArrayLike<number>, qOffset: number, out: Float32Array | Float64Array, outOffset: number): void {
  let x = q[qOffset], y = q[qOffset + 1], z = q[qOffset + 2], w = q[qOffset + 3];
  if (w < 0) {
    x = -x; y = -y; z = -z; w = -w;
  }
  const sinHalf = Math.sqrt(x * x + y * y + z * z);
  if (sinHalf < 1e-9) {
    // Small angle: angle·axis ≈ 2·(x, y, z).
    out[outOffset] = 2 * x;
    out[outOffset + 1] = 2 * y;
    out[outOffset + 2] = 2 * z;
    return;
  }
  const angle = 2 * Math.atan2(sinHalf, w);
  const scale = angle / sinHalf;
  out[outOffset] = x * scale;
  out[outOffset + 1] = y * scale;
  out[outOffset + 2] = z * scale;
}

/** Writes the unit quaternion of the rotation vector v into out[outOffset..+3]. */
export function scaledAxisToQuaternion(v: ArrayLike<number>, vOffset: number, out: Float32Array | Float64Array, outOffset: number): void {
  const x = v[vOffset], y = v[vOffset + 1], z = v[vOffset + 2];
  const angle = Math.sqrt(x * x + y * y + z * z);
  if (angle < 1e-9) {
    out[outOffset] = x / 2;
    out[outOffset + 1] = y / 2;
    out[outOffset + 2] = z / 2;
    out[outOffset + 3] = 1;
    const norm = Math.sqrt(out[outOffset] * out[outOffset] + out[outOffset + 1] * out[outOffset + 1] + out[outOffset + 2] * out[outOffset + 2] + 1 * 1);
    for (let i = 0; i < 4; i++) out[outOffset + i] /= norm;
    return;
  }
  const s = Math.sin(angle / 2) / angle;
  out[outOffset] = x * s;
  out[outOffset + 1] = y * s;
  out[outOffset + 2] = z * s;
  out[outOffset + 3] = Math.cos(angle / 2);
}

/** Copies `count` quaternions [count×4] between flat arrays, element by element (a subarray view would allocate). */
export function copyQuaternionsFlat(from: ArrayLike<number>, fromOffset: number, to: Float32Array | Float64Array, toOffset: number, count: number): void {
  for (let i = 0; i < count * 4; i++) to[toOffset + i] = from[fromOffset + i];
}

/** out = a · b (Hamilton product) on flat arrays; out may alias a or b. */
export function multiplyQuaternionsFlat(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: Float32Array | Float64Array, oo: number): void {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  out[oo] = ax * bw + aw * bx + ay * bz - az * by;
  out[oo + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[oo + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[oo + 3] = aw * bw - ax * bx - ay * by - az * bz;
}

/** out = a⁻¹ · b for unit quaternions; out may alias a or b. */
export function multiplyInverseFirstFlat(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: Float32Array | Float64Array, oo: number): void {
  const ax = -a[ao], ay = -a[ao + 1], az = -a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  out[oo] = ax * bw + aw * bx + ay * bz - az * by;
  out[oo + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[oo + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[oo + 3] = aw * bw - ax * bx - ay * by - az * bz;
}

/** out = a · b⁻¹ for unit quaternions; out may alias a or b. */
export function multiplyInverseSecondFlat(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: Float32Array | Float64Array, oo: number): void {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = -b[bo], by = -b[bo + 1], bz = -b[bo + 2], bw = b[bo + 3];
  out[oo] = ax * bw + aw * bx + ay * bz - az * by;
  out[oo + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[oo + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[oo + 3] = aw * bw - ax * bx - ay * by - az * bz;
}
