/**
 * Octahedral mapping of unit directions onto a square grid (used for the direction-coverage
 * block of the segment database and by the pose-constraint cue). Cells are equal-area-ish and
 * the map has no singularity, unlike latitude/longitude.
 */

/** Grid cell (row-major index in [0, size²)) of the direction (x, y, z); y is the "up" pole. */
export function octahedralCell(x: number, y: number, z: number, size: number): number {
  const sum = Math.abs(x) + Math.abs(y) + Math.abs(z) || 1;
  let u = x / sum;
  let v = z / sum;
  if (y < 0) {
    const uu = (1 - Math.abs(v)) * (u >= 0 ? 1 : -1);
    const vv = (1 - Math.abs(u)) * (v >= 0 ? 1 : -1);
    u = uu;
    v = vv;
  }
  const column = Math.min(size - 1, Math.max(0, Math.floor(((u + 1) / 2) * size)));
  const row = Math.min(size - 1, Math.max(0, Math.floor(((v + 1) / 2) * size)));
  return row * size + column;
}
