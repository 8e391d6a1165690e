/**
 * Average of unit quaternions as the rotation that maximises Σ (q̄ · q_i)² (Markley et al. 2007):
 * the principal eigenvector of M = Σ q_i q_iᵀ, found by power iteration started from the
 * hemisphere-aligned sum. The result is sign-independent (q and −q count as the same rotation)
 * and is returned in the hemisphere w ≥ 0.
 *
 * @param quaternions flat [n × stride] array; quaternion i starts at offset + i·stride.
 * @param out receives x, y, z, w at outOffset.
 */
export function averageQuaternions(
  quaternions: ArrayLike<number>,
  offset: number,
  count: number,
  stride: number,
  out: Float32Array | Float64Array,
  outOffset: number,
): void {
  if (count <= 0) throw new RangeError('averageQuaternions needs at least one quaternion');
  const m = new Float64Array(16);
  // Hemisphere-aligned sum as the start vector (align every sample with the first one).
  let sx = 0, sy = 0, sz = 0, sw = 0;
  const fx = quaternions[offset], fy = quaternions[offset + 1], fz = quaternions[offset + 2], fw = quaternions[offset + 3];
  for (let i = 0; i < count; i++) {
    const o = offset + i * stride;
    const q = [quaternions[o], quaternions[o + 1], quaternions[o + 2], quaternions[o + 3]];
    const sign = q[0] * fx + q[1] * fy + q[2] * fz + q[3] * fw < 0 ? -1 : 1;
    sx += sign * q[0]; sy += sign * q[1]; sz += sign * q[2]; sw += sign * q[3];
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) m[r * 4 + c] += q[r] * q[c];
  }
  let v = [sx, sy, sz, sw];
  let norm = Math.hypot(v[0], v[1], v[2], v[3]);
  if (norm < 1e-12) v = [fx, fy, fz, fw], norm = Math.hypot(fx, fy, fz, fw);
  v = v.map((c) => c / norm);
  for (let iteration = 0; iteration < 32; iteration++) {
    const next = [0, 0, 0, 0];
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) next[r] += m[r * 4 + c] * v[c];
    const n = Math.hypot(next[0], next[1], next[2], next[3]);
    if (n < 1e-12) break;
    const change = Math.abs(next[0] / n - v[0]) + Math.abs(next[1] / n - v[1]) + Math.abs(next[2] / n - v[2]) + Math.abs(next[3] / n - v[3]);
    v = next.map((c) => c / n);
    if (change < 1e-10) break;
  }
  const sign = v[3] < 0 ? -1 : 1;
  out[outOffset] = sign * v[0];
  out[outOffset + 1] = sign * v[1];
  out[outOffset + 2] = sign * v[2];
  out[outOffset + 3] = sign * v[3];
}
