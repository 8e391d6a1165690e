/**
 * Heading (yaw about +y) of a rotation, and its removal, for body-centred frames.
 * Angles in radians; heading 0 means the body faces +z.
 */

/** Yaw of the rotation's forward axis (+z) projected on the floor plane, radians. */
export function headingOf(q: ArrayLike<number>, offset = 0): number {
  const x = q[offset];
  const y = q[offset + 1];
  const z = q[offset + 2];
  const w = q[offset + 3];
  // Rotated +z axis: (2(xz + wy), 2(yz − wx), 1 − 2(x² + y²)).
  const forwardX = 2 * (x * z + w * y);
  const forwardZ = 1 - 2 * (x * x + y * y);
  return Math.atan2(forwardX, forwardZ);
}

/**
 * Writes Ry(−heading) · q into out (the rotation with its heading removed).
 * `out` may alias `q`.
 */
export function removeHeading(q: ArrayLike<number>, qOffset: number, heading: number, out: Float32Array | Float64Array, outOffset: number): void {
  // Ry(−h) = (0, −sin(h/2), 0, cos(h/2)); product a·b with a = (0, ay, 0, aw).
  const ay = -Math.sin(heading / 2);
  const aw = Math.cos(heading / 2);
  const bx = q[qOffset];
  const by = q[qOffset + 1];
  const bz = q[qOffset + 2];
  const bw = q[qOffset + 3];
  out[outOffset] = aw * bx + ay * bz;
  out[outOffset + 1] = aw * by + ay * bw;
  out[outOffset + 2] = aw * bz - ay * bx;
  out[outOffset + 3] = aw * bw - ay * by;
}

/** Rotates the vector (x, z) on the floor plane by −heading (into the body-centred frame). */
export function rotateFloorVector(x: number, z: number, heading: number, out: Float32Array | Float64Array, outOffset: number): void {
  const c = Math.cos(heading);
  const s = Math.sin(heading);
  // Ry(−h) applied to (x, 0, z): x' = c·x − s·z, z' = s·x + c·z.
  out[outOffset] = c * x - s * z;
  out[outOffset + 1] = s * x + c * z;
}
