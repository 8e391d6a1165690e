import { BONE_COUNT } from '../../skeleton/canonicalSkeleton';
import { octahedralCell } from '../../math/octahedral';
import { COVERAGE_GRID } from '../../database/segmentsFormat';

/**
 * Cue (c), pose constraints (method.md §2.2): a bone's direction in its parent's frame must be
 * one the stored motion shows. The database counts, per bone, the frames whose bone direction
 * falls in each cell of a 16×16 octahedral grid (`coverage`, [B×256]); a knee bent backwards
 * or an arm through the chest lands in cells no captured person ever reached.
 *
 * A distance map per bone (built once) holds, for every cell, how many cells away (8-neighbour
 * steps, across the folded edges of the octahedral map) the nearest covered cell is; a
 * direction passes when that distance is ≤ `dilation`, so the grid's coarse cells and the
 * limited database do not reject poses next to what was captured.
 */
const CELLS = COVERAGE_GRID * COVERAGE_GRID;
/** Distance value for "no covered cell at all" (a bone the database never moves: no constraint). */
export const NO_COVERAGE = 255;

/** Steps one cell in (dr, dc) on the folded octahedral grid; returns the cell index. */
function neighbour(row: number, column: number, dr: number, dc: number, size: number): number {
  let r = row + dr;
  let c = column + dc;
  // The square's edges fold onto themselves mirrored about their midpoints (octahedral map).
  if (c < 0) {
    c = 0;
    r = size - 1 - r;
  } else if (c >= size) {
    c = size - 1;
    r = size - 1 - r;
  }
  if (r < 0) {
    r = 0;
    c = size - 1 - c;
  } else if (r >= size) {
    r = size - 1;
    c = size - 1 - c;
  }
  return r * size + c;
}

/**
 * Builds the per-bone distance map [B×256] from the database coverage: cells seen in at least
 * `minCount` frames are covered (distance 0). Allocates (construction time).
 */
export function buildCoverageDistance(coverage: Uint8Array, minCount: number): Uint8Array {
  const size = COVERAGE_GRID;
  const distance = new Uint8Array(BONE_COUNT * CELLS).fill(NO_COVERAGE);
  const queue = new Int32Array(CELLS);
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    const base = bone * CELLS;
    let head = 0;
    let tail = 0;
    for (let cell = 0; cell < CELLS; cell++) {
      if (coverage[base + cell] >= minCount) {
        distance[base + cell] = 0;
        queue[tail++] = cell;
      }
    }
    // Breadth-first from every covered cell at once: Chebyshev distance on the folded grid.
    while (head < tail) {
      const cell = queue[head++];
      const row = Math.floor(cell / size);
      const column = cell % size;
      const next = distance[base + cell] + 1;
      for (let dr = -1; dr <= 1; dr++) {
        for (let dc = -1; dc <= 1; dc++) {
          if (dr === 0 && dc === 0) continue;
          const n = neighbour(row, column, dr, dc, size);
          if (distance[base + n] > next) {
            distance[base + n] = next;
            queue[tail++] = n;
          }
        }
      }
    }
  }
  return distance;
}

/** Mean angular size of one cell of the 16×16 octahedral grid (4π/256 sr), radians. */
export const COVERAGE_CELL_ANGLE = Math.sqrt((4 * Math.PI) / (COVERAGE_GRID * COVERAGE_GRID));

/**
 * Writes outScore [B]: distance in cells from the bone's direction to the nearest covered cell
 * divided by (dilation + noise cells + 1), so ≥ 1 means "not a pose the stored motion shows"; 0 where the
 * bone is not known or the database has no coverage for it. Also writes outCell [B] (the cell,
 * or −1) for the overlay and tests. Allocates nothing.
 *
 * @param direction [B×3] unit bone directions in the parent frames (boneDirections), valid [B]
 * @param noiseCells [B] extra cells allowed for the sensor noise of each bone's direction
 */
export function coverageCue(direction: Float32Array, valid: Uint8Array, distance: Uint8Array, dilation: number, noiseCells: Float32Array, outScore: Float32Array, outCell: Int16Array): void {
  for (let bone = 0; bone < BONE_COUNT; bone++) {
    outScore[bone] = 0;
    outCell[bone] = -1;
    if (valid[bone] !== 1) continue;
    const cell = octahedralCell(direction[bone * 3], direction[bone * 3 + 1], direction[bone * 3 + 2], COVERAGE_GRID);
    outCell[bone] = cell;
    const d = distance[bone * CELLS + cell];
    if (d === NO_COVERAGE) continue;
    outScore[bone] = d / (dilation + noiseCells[bone] + 1);
  }
}
