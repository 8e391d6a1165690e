import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { decodeRotation, ROTATION_BYTES } from '../database/rotationCodec';
import type { SegmentDatabase } from '../database/SegmentDatabase';

/**
 * k-nearest-neighbour search over segments (method.md §2.4.1): the distance between the
 * reliable bones' body-space rotations now and each segment's time-averaged rotations,
 *   D(s) = Σ_j w_j · (1 − |q_j · m_sj|),
 * a distance on rotations (1 − |cos(θ/2)| grows with the angle θ between them, and q and −q
 * are the same rotation), not on raw quaternion components.
 *
 * Speed: at construction the means are sorted into a tree of bounding boxes (a k-d tree: each
 * node splits its segments at the median of the quaternion component along which its cell is
 * widest, down to leaves of at most LEAF_SEGMENTS; each node's box is then the exact box of its
 * segments). A box bounds the distance from below (for m in
 * the box, |±q − m|² ≥ the squared distance from ±q to the box, and 1 − q·m = |q − m|²/2), so
 * the search walks the tree nearest box first and skips every box whose bound is no closer than
 * the K-th best found so far. Bones are summed in the order of how much their means vary, so
 * sums exceed the bound early. Similar segments share leaves wherever they are in the file, so
 * the cost grows with how many segments lie near the query rather than with the database's size.
 *
 * Why the leaves are large: on a database whose segments all differ (varySegmentDatabase.ts;
 * 75,331 segments at 1,000,000 frames) a query lies 10–15° per bone from its 10th neighbour, so
 * boxes bound little. With leaves of 16 a search read 3,100 segments (median) through 1,600
 * nodes, and the time went to the nodes' bounds and to cache misses on the means rather than to
 * the distances; splitting along principal directions, or bounding by balls (per bone or over
 * all bones together) instead of boxes, visited hardly fewer. So leaves hold up to
 * LEAF_SEGMENTS, and a leaf is scanned a bone at a time over all its segments from means stored
 * bone-major ([B × segments × 4]: one bone of a leaf is one contiguous run), dropping a segment
 * once its sum reaches the K-th best; the query is turned into the w ≥ 0 hemisphere of the
 * means, so a box's bound against −q is worked out only where it can be the smaller one. At 1M
 * frames a search takes half the time it did (1.3 against 2.5 ms over recorded queries, cache
 * cold), though it reads 20,900 segments instead of 3,100. None of this changes a result: every
 * distance is summed over the same bones in the same order as before, and a segment is dropped
 * only when its distance, or a lower bound of it, is no smaller than the K-th best so far (ties
 * between equal distances may come out in another order). The means are decoded once, in tree
 * order; the search allocates nothing.
 */
/** Most segments in a leaf of the tree. */
export const LEAF_SEGMENTS = 256;

export class SegmentSearch {
  readonly segments: number;
  /** Decoded means in tree order, bone-major [B × segments × 4], hemisphere w ≥ 0. */
  private readonly means: Float32Array;
  /** Segment index at each tree position. */
  private readonly order: Int32Array;
  /** Per node: first position, end position (half-open), left child, right child (−1 in leaves). */
  private readonly nodes: Int32Array;
  /** Per node and bone: centre xyzw, half-width xyzw of the box of the means below it (widened by the float rounding of the centre). */
  private readonly boxes: Float32Array;
  private readonly nodeCount: number;
  private readonly stackNodes: Int32Array;
  private readonly stackBounds: Float64Array;
  private readonly boneList = new Int32Array(BONE_COUNT);
  /** Bones ordered by how much their means vary over the segments, most first: early exit comes sooner. */
  private readonly boneOrder = new Int32Array(BONE_COUNT);
  /** The query of the current call, each bone in the hemisphere w ≥ 0 [B × 4]. */
  private readonly query = new Float64Array(BONE_COUNT * 4);
  /** Partial distances of the segments of the leaf being scanned, and those (by leaf position) still below the bound. */
  private readonly partial: Float64Array;
  private readonly open: Int32Array;

  constructor(database: SegmentDatabase) {
    const n = (this.segments = database.segments);
    const decoded = new Float32Array(n * BONE_COUNT * 4);
    for (let i = 0; i < n * BONE_COUNT; i++) {
      decodeRotation(database.segmentMeans, i * ROTATION_BYTES, decoded, i * 4);
      if (decoded[i * 4 + 3] < 0) for (let c = 0; c < 4; c++) decoded[i * 4 + c] = -decoded[i * 4 + c];
    }
    this.order = Int32Array.from({ length: n }, (_, s) => s);
    const maxNodes = Math.max(1, 2 * Math.ceil(n / (LEAF_SEGMENTS / 2)));
    this.nodes = new Int32Array(maxNodes * 4);
    this.boxes = new Float32Array(maxNodes * BONE_COUNT * 8);
    const built = buildTree(decoded, this.order, this.nodes, this.boxes);
    this.nodeCount = built.nodes;
    toCentreAndHalfWidth(this.boxes, built.nodes);
    this.stackNodes = new Int32Array(built.depth + 2);
    this.stackBounds = new Float64Array(built.depth + 2);
    let largestLeaf = 1;
    for (let node = 0; node < built.nodes; node++) {
      if (this.nodes[node * 4 + 2] < 0) largestLeaf = Math.max(largestLeaf, this.nodes[node * 4 + 1] - this.nodes[node * 4]);
    }
    this.partial = new Float64Array(largestLeaf);
    this.open = new Int32Array(largestLeaf);
    this.means = new Float32Array(n * BONE_COUNT * 4);
    for (let p = 0; p < n; p++) {
      const from = this.order[p] * BONE_COUNT * 4;
      for (let b = 0; b < BONE_COUNT; b++) {
        const to = (b * n + p) * 4;
        for (let c = 0; c < 4; c++) this.means[to + c] = decoded[from + b * 4 + c];
      }
    }
    const spread = new Float64Array(BONE_COUNT);
    for (let b = 0; b < BONE_COUNT; b++) {
      // Mean of 1 − |m · m̄| over the segments, against segment 0's mean as a reference.
      const r = b * 4;
      for (let s = 0; s < n; s++) {
        const m = (s * BONE_COUNT + b) * 4;
        const dot = decoded[m] * decoded[r] + decoded[m + 1] * decoded[r + 1] + decoded[m + 2] * decoded[r + 2] + decoded[m + 3] * decoded[r + 3];
        spread[b] += 1 - Math.abs(dot);
      }
    }
    Array.from({ length: BONE_COUNT }, (_, b) => b)
      .sort((a, b) => spread[b] - spread[a] || a - b)
      .forEach((bone, i) => (this.boneOrder[i] = bone));
  }

  /** Segments whose distance the last nearest() call started to sum (for tests and benchmarks). */
  visited = 0;

  /** Nodes in the tree (for tests and benchmarks). */
  get treeNodes(): number {
    return this.nodeCount;
  }

  /** Writes segment `segment`'s decoded mean rotations ([B × 4], w ≥ 0) into out at offset. */
  segmentMean(segment: number, out: Float32Array, offset = 0): void {
    const p = this.positionOf(segment);
    for (let b = 0; b < BONE_COUNT; b++) {
      for (let c = 0; c < 4; c++) out[offset + b * 4 + c] = this.means[(b * this.segments + p) * 4 + c];
    }
  }

  private positionOf(segment: number): number {
    for (let p = 0; p < this.segments; p++) if (this.order[p] === segment) return p;
    throw new RangeError(`segment ${segment} is not in the database (${this.segments} segments)`);
  }

  /**
   * The k segments nearest to `query` ([B×4] body-space rotations) over the bones with
   * mask[b] = 1, weighted by weights[b]. Writes segment indices and distances, nearest
   * first, into outSegments / outDistances (length ≥ k) and returns how many were found.
   */
  nearest(query: Float32Array, mask: Uint8Array, weights: Float32Array, k: number, outSegments: Int32Array, outDistances: Float64Array): number {
    let bones = 0;
    for (let i = 0; i < BONE_COUNT; i++) {
      const b = this.boneOrder[i];
      if (mask[b] && weights[b] > 0) this.boneList[bones++] = b;
    }
    // q and −q are one rotation and |q · m| does not change with the sign: take each bone's w ≥ 0.
    const q = this.query;
    for (let b = 0; b < BONE_COUNT; b++) {
      const sign = query[b * 4 + 3] < 0 ? -1 : 1;
      for (let c = 0; c < 4; c++) q[b * 4 + c] = sign * query[b * 4 + c];
    }
    this.visited = 0;
    if (k <= 0 || this.segments === 0) return 0;
    let found = 0;
    let visited = 0;
    let top = 0;
    this.stackNodes[top] = 0;
    this.stackBounds[top++] = 0;
    while (top > 0) {
      const node = this.stackNodes[--top];
      if (found === k && this.stackBounds[top] >= outDistances[k - 1]) continue;
      const left = this.nodes[node * 4 + 2];
      if (left >= 0) {
        const right = this.nodes[node * 4 + 3];
        const worst = found === k ? outDistances[k - 1] : Infinity;
        const leftBound = this.lowerBound(left, weights, bones, worst);
        const rightBound = this.lowerBound(right, weights, bones, worst);
        // Farther child below the nearer one, so the nearer is searched first.
        const near = leftBound <= rightBound ? left : right;
        const far = near === left ? right : left;
        const nearBound = near === left ? leftBound : rightBound;
        const farBound = near === left ? rightBound : leftBound;
        if (farBound < worst) {
          this.stackNodes[top] = far;
          this.stackBounds[top++] = farBound;
        }
        if (nearBound < worst) {
          this.stackNodes[top] = near;
          this.stackBounds[top++] = nearBound;
        }
        continue;
      }
      const first = this.nodes[node * 4];
      const count = this.nodes[node * 4 + 1] - first;
      visited += count;
      found = this.scanLeaf(first, count, weights, bones, k, found, outSegments, outDistances);
    }
    this.visited = visited;
    return found;
  }

  /**
   * Distances of the leaf's segments, a bone at a time over the whole leaf (one bone of a leaf
   * is contiguous in `means`); a segment's sum stops once it reaches the K-th best as it was
   * when the leaf began, a bound no smaller than the one in force when the segment is inserted,
   * so the same segments are kept as with a scan one segment at a time. Returns the new count.
   */
  private scanLeaf(first: number, count: number, weights: Float32Array, bones: number, k: number, found: number, outSegments: Int32Array, outDistances: Float64Array): number {
    const partial = this.partial;
    const means = this.means;
    const q = this.query;
    const n = this.segments;
    const start = found === k ? outDistances[k - 1] : Infinity;
    const open = this.open;
    for (let j = 0; j < count; j++) {
      partial[j] = 0;
      open[j] = j;
    }
    let opened = count;
    // A term is below 0 only where rounding puts |q · m| above 1; then a sum can shrink, and
    // stopping at `start` instead of the bound of the moment could keep a segment the other
    // scan drops, so such a leaf is scanned again a segment at a time.
    let shrank = false;
    for (let i = 0; i < bones && opened > 0; i++) {
      const b = this.boneList[i];
      const w = weights[b];
      const qx = q[b * 4], qy = q[b * 4 + 1], qz = q[b * 4 + 2], qw = q[b * 4 + 3];
      const base = (b * n + first) * 4;
      let still = 0;
      for (let o = 0; o < opened; o++) {
        const j = open[o];
        const m = base + j * 4;
        const term = w * (1 - Math.abs(qx * means[m] + qy * means[m + 1] + qz * means[m + 2] + qw * means[m + 3]));
        if (term < 0) shrank = true;
        const distance = partial[j] + term;
        partial[j] = distance;
        if (distance < start) open[still++] = j;
      }
      opened = still;
    }
    if (shrank) return this.scanLeafInOrder(first, count, weights, bones, k, found, outSegments, outDistances);
    for (let j = 0; j < count; j++) {
      const distance = partial[j];
      if (found === k && distance >= outDistances[k - 1]) continue;
      found = this.insert(distance, this.order[first + j], k, found, outSegments, outDistances);
    }
    return found;
  }

  /** The leaf scanned one segment at a time, each sum stopping at the K-th best of the moment. */
  private scanLeafInOrder(first: number, count: number, weights: Float32Array, bones: number, k: number, found: number, outSegments: Int32Array, outDistances: Float64Array): number {
    const means = this.means;
    const q = this.query;
    const n = this.segments;
    for (let p = first; p < first + count; p++) {
      const limit = found === k ? outDistances[k - 1] : Infinity;
      let distance = 0;
      for (let i = 0; i < bones && distance < limit; i++) {
        const b = this.boneList[i];
        const m = (b * n + p) * 4;
        distance += weights[b] * (1 - Math.abs(q[b * 4] * means[m] + q[b * 4 + 1] * means[m + 1] + q[b * 4 + 2] * means[m + 2] + q[b * 4 + 3] * means[m + 3]));
      }
      if (distance >= limit) continue;
      found = this.insert(distance, this.order[p], k, found, outSegments, outDistances);
    }
    return found;
  }

  /** Inserts a candidate into the sorted list (the K-th best drops out when it is full); returns the new count. */
  private insert(distance: number, segment: number, k: number, found: number, outSegments: Int32Array, outDistances: Float64Array): number {
    let at = found < k ? found++ : k - 1;
    while (at > 0 && outDistances[at - 1] > distance) {
      outDistances[at] = outDistances[at - 1];
      outSegments[at] = outSegments[at - 1];
      at--;
    }
    outDistances[at] = distance;
    outSegments[at] = segment;
    return found;
  }

  /**
   * Lower bound of D over the segments below `node`, stopping once it reaches `limit`: per bone,
   * half the squared distance from q, or from −q, to the box, whichever is smaller. The query is
   * in w ≥ 0 and so is the box, so −q is at least q_w + min w from it along w alone, and its
   * distance is summed only when that is less than q's.
   */
  private lowerBound(node: number, weights: Float32Array, bones: number, limit: number): number {
    const boxes = this.boxes;
    const query = this.query;
    let bound = 0;
    for (let i = 0; i < bones && bound < limit; i++) {
      const b = this.boneList[i];
      const o = (node * BONE_COUNT + b) * 8;
      const qx = query[b * 4], qy = query[b * 4 + 1], qz = query[b * 4 + 2], qw = query[b * 4 + 3];
      const cx = boxes[o], cy = boxes[o + 1], cz = boxes[o + 2], cw = boxes[o + 3];
      const hx = boxes[o + 4], hy = boxes[o + 5], hz = boxes[o + 6], hw = boxes[o + 7];
      // Per component, how far the value lies outside [centre − half, centre + half].
      let plus = 0;
      let t = Math.abs(qx - cx) - hx;
      if (t > 0) plus += t * t;
      t = Math.abs(qy - cy) - hy;
      if (t > 0) plus += t * t;
      t = Math.abs(qz - cz) - hz;
      if (t > 0) plus += t * t;
      t = Math.abs(qw - cw) - hw;
      if (t > 0) plus += t * t;
      t = Math.abs(qw + cw) - hw;
      const minusW = t > 0 ? t * t : 0;
      if (minusW < plus) {
        let minus = minusW;
        t = Math.abs(qx + cx) - hx;
        if (t > 0) minus += t * t;
        t = Math.abs(qy + cy) - hy;
        if (t > 0) minus += t * t;
        t = Math.abs(qz + cz) - hz;
        if (t > 0) minus += t * t;
        if (minus < plus) plus = minus;
      }
      bound += (weights[b] * plus) / 2;
    }
    return bound;
  }
}

/**
 * Turns boxes of [min xyzw, max xyzw] per node and bone into [centre xyzw, half-width xyzw],
 * in place. The half-width is widened past the float rounding of the centre, so the box only
 * grows and its bound stays a lower bound.
 */
function toCentreAndHalfWidth(boxes: Float32Array, nodes: number): void {
  for (let i = 0; i < nodes * BONE_COUNT; i++) {
    for (let c = 0; c < 4; c++) {
      const lo = boxes[i * 8 + c];
      const hi = boxes[i * 8 + 4 + c];
      const centre = Math.fround((lo + hi) / 2);
      boxes[i * 8 + c] = centre;
      boxes[i * 8 + 4 + c] = Math.max(hi - centre, centre - lo) * (1 + 1e-6) + 1e-7;
    }
  }
}

const COMPONENTS = BONE_COUNT * 4;

/**
 * Builds the k-d tree over the decoded means ([segments × B × 4]): reorders `order` into tree
 * order and fills `nodes` (first, end, left, right per node) and `boxes` (per node and bone:
 * min xyzw, max xyzw). Each node splits at the median of the widest side of its cell (the
 * root's box, narrowed by the splits above it), which needs one pass over the segments per
 * level for the keys only; the exact boxes are then made bottom-up: a leaf's from its segments,
 * a parent's as the union of its children's. Allocates only scratch arrays.
 */
function buildTree(decoded: Float32Array, order: Int32Array, nodes: Int32Array, boxes: Float32Array): { nodes: number; depth: number } {
  const n = order.length;
  const key = new Float32Array(n);
  // Depth first, at most one sibling waits per level, and halving splits keep the depth within
  // ⌈log2 n⌉. A pending node's cell (lo, hi per component) lives in slot 2·level + side: its
  // children (one level deeper) never overwrite a cell that is still waiting.
  const levels = Math.ceil(Math.log2(n + 2)) + 2;
  const cells = new Float32Array(levels * 2 * 2 * COMPONENTS);
  // Pending nodes: index, first, end, level, side.
  const pending = new Int32Array(5 * (levels + 2));
  let top = 0;
  let count = 0;
  let depth = 0;
  const push = (first: number, end: number, level: number, side: number): number => {
    const node = count++;
    nodes[node * 4] = first;
    nodes[node * 4 + 1] = end;
    nodes[node * 4 + 2] = -1;
    nodes[node * 4 + 3] = -1;
    pending[top++] = node;
    pending[top++] = first;
    pending[top++] = end;
    pending[top++] = level;
    pending[top++] = side;
    return node;
  };
  exactBox(decoded, order, 0, n, boxes, 0);
  for (let i = 0; i < COMPONENTS; i++) {
    cells[i] = boxes[(i >> 2) * 8 + (i & 3)];
    cells[COMPONENTS + i] = boxes[(i >> 2) * 8 + 4 + (i & 3)];
  }
  push(0, n, 0, 0);
  while (top > 0) {
    const side = pending[--top];
    const level = pending[--top];
    const end = pending[--top];
    const first = pending[--top];
    const node = pending[--top];
    depth = Math.max(depth, level);
    const cell = (level * 2 + side) * 2 * COMPONENTS;
    let widest = 0;
    let width = -1;
    for (let i = 0; i < COMPONENTS; i++) {
      const w = cells[cell + COMPONENTS + i] - cells[cell + i];
      if (w > width) {
        width = w;
        widest = i;
      }
    }
    if (end - first <= LEAF_SEGMENTS || !(width > 0)) {
      exactBox(decoded, order, first, end, boxes, node);
      continue;
    }
    const middle = (first + end) >> 1;
    for (let p = first; p < end; p++) key[p] = decoded[order[p] * COMPONENTS + widest];
    selectNth(order, key, first, end, middle);
    const split = key[middle];
    if (cells[cell + widest] === split && cells[cell + COMPONENTS + widest] === split) {
      exactBox(decoded, order, first, end, boxes, node);
      continue;
    }
    // The children's cells: this one cut at the split (keys before middle are ≤ split, the rest ≥).
    const leftCell = ((level + 1) * 2) * 2 * COMPONENTS;
    const rightCell = leftCell + 2 * COMPONENTS;
    cells.copyWithin(leftCell, cell, cell + 2 * COMPONENTS);
    cells.copyWithin(rightCell, cell, cell + 2 * COMPONENTS);
    cells[leftCell + COMPONENTS + widest] = split;
    cells[rightCell + widest] = split;
    nodes[node * 4 + 2] = push(first, middle, level + 1, 0);
    nodes[node * 4 + 3] = push(middle, end, level + 1, 1);
  }
  // Exact boxes of the inner nodes, children first (they were made after their parents).
  for (let node = count - 1; node >= 0; node--) {
    const left = nodes[node * 4 + 2];
    if (left < 0) continue;
    const right = nodes[node * 4 + 3];
    const o = node * BONE_COUNT * 8;
    const a = left * BONE_COUNT * 8;
    const b = right * BONE_COUNT * 8;
    for (let i = 0; i < BONE_COUNT * 8; i++) {
      const isMin = (i & 4) === 0;
      boxes[o + i] = isMin ? Math.min(boxes[a + i], boxes[b + i]) : Math.max(boxes[a + i], boxes[b + i]);
    }
  }
  return { nodes: count, depth };
}

/** Exact box of the means at order[first, end) into node `node` of boxes. */
function exactBox(decoded: Float32Array, order: Int32Array, first: number, end: number, boxes: Float32Array, node: number): number {
  const box = node * BONE_COUNT * 8;
  for (let i = 0; i < COMPONENTS; i++) {
    const o = box + (i >> 2) * 8 + (i & 3);
    boxes[o] = Infinity;
    boxes[o + 4] = -Infinity;
  }
  for (let p = first; p < end; p++) {
    const m = order[p] * COMPONENTS;
    for (let b = 0; b < BONE_COUNT; b++) {
      const o = box + b * 8;
      for (let c = 0; c < 4; c++) {
        const v = decoded[m + b * 4 + c];
        if (v < boxes[o + c]) boxes[o + c] = v;
        if (v > boxes[o + 4 + c]) boxes[o + 4 + c] = v;
      }
    }
  }
  return node;
}

/**
 * Reorders order[start, end) so that the entry at `nth` has the key it would have if sorted by
 * key (ties by segment index, so the tree does not depend on the sort's luck), smaller before
 * and larger after it. Quickselect; keys move with their entries.
 */
function selectNth(order: Int32Array, key: Float32Array, start: number, end: number, nth: number): void {
  let lo = start;
  let hi = end - 1;
  while (hi > lo) {
    // Median of three as the pivot, moved to hi.
    const mid = (lo + hi) >> 1;
    if (before(order, key, mid, lo)) swap(order, key, mid, lo);
    if (before(order, key, hi, lo)) swap(order, key, hi, lo);
    if (before(order, key, mid, hi)) swap(order, key, mid, hi);
    let store = lo;
    for (let i = lo; i < hi; i++) if (before(order, key, i, hi)) swap(order, key, i, store++);
    swap(order, key, store, hi);
    if (store === nth) return;
    if (store < nth) lo = store + 1;
    else hi = store - 1;
  }
}

function before(order: Int32Array, key: Float32Array, a: number, b: number): boolean {
  return key[a] < key[b] || (key[a] === key[b] && order[a] < order[b]);
}

function swap(order: Int32Array, key: Float32Array, a: number, b: number): void {
  const o = order[a];
  order[a] = order[b];
  order[b] = o;
  const k = key[a];
  key[a] = key[b];
  key[b] = k;
}
