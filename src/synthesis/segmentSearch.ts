import { BONE_COUNT } from '../skeleton/canonicalSkeleton';
import { decodeRotation, ROTATION_BYTES } from '../database/rotationCodec';
import type { SegmentDatabase } from '../database/SegmentDatabase';
import { SEGMENTS_PER_BOX } from '../database/segmentsFormat';

/**
 * k-nearest-neighbour search over segments (method.md §2.4.1): the distance between the
 * reliable bones' body-space rotations now and each segment's time-averaged rotations,
 *   D(s) = Σ_j w_j · (1 − |q_j · m_sj|),
 * a distance on rotations (1 − |cos(θ/2)| grows with the angle θ between them, and q and −q
 * are the same rotation), not on raw quaternion components.
 *
 * Speed: boxes over SEGMENTS_PER_BOX consecutive segments bound the distance from below
 * (for m in a box, |±q − m|² ≥ the squared distance from ±q to the box, and
 * 1 − q·m = |q − m|²/2), so whole boxes are skipped once K candidates are closer; inside a
 * box, a segment's sum stops as soon as it exceeds the K-th best. A second level of boxes over
 * 64 segments skips four boxes at once; bones are summed in the order of how much their means
 * vary, so the sums exceed the bound early. The means are decoded once
 * at construction (segments × B × 4 floats); the search allocates nothing.
 */
/** Boxes per second-level group (4 × 16 = 64 segments), as motion-matching.md's two levels. */
export const BOXES_PER_GROUP = 4;

export class SegmentSearch {
  readonly segments: number;
  /** Decoded means [segments × B × 4], hemisphere w ≥ 0. */
  readonly means: Float32Array;
  private readonly boxes: Float32Array;
  /** Second level: boxes over BOXES_PER_GROUP consecutive boxes (64 segments), built at construction. */
  private readonly groups: Float32Array;
  private readonly boneList = new Int32Array(BONE_COUNT);
  /** Bones ordered by how much their means vary over the segments, most first: early exit comes sooner. */
  private readonly boneOrder = new Int32Array(BONE_COUNT);

  constructor(database: SegmentDatabase) {
    this.segments = database.segments;
    this.boxes = database.segmentBoxes;
    const boxCount = Math.ceil(this.segments / SEGMENTS_PER_BOX);
    const groupCount = Math.ceil(boxCount / BOXES_PER_GROUP);
    this.groups = new Float32Array(groupCount * BONE_COUNT * 8);
    for (let g = 0; g < groupCount; g++) {
      for (let i = 0; i < BONE_COUNT * 4; i++) {
        const bone = i >> 2;
        const c = i & 3;
        let lo = Infinity;
        let hi = -Infinity;
        for (let box = g * BOXES_PER_GROUP; box < Math.min(boxCount, (g + 1) * BOXES_PER_GROUP); box++) {
          lo = Math.min(lo, this.boxes[(box * BONE_COUNT + bone) * 8 + c]);
          hi = Math.max(hi, this.boxes[(box * BONE_COUNT + bone) * 8 + 4 + c]);
        }
        this.groups[(g * BONE_COUNT + bone) * 8 + c] = lo;
        this.groups[(g * BONE_COUNT + bone) * 8 + 4 + c] = hi;
      }
    }
    this.means = new Float32Array(database.segments * BONE_COUNT * 4);
    for (let i = 0; i < database.segments * BONE_COUNT; i++) {
      decodeRotation(database.segmentMeans, i * ROTATION_BYTES, this.means, i * 4);
      if (this.means[i * 4 + 3] < 0) for (let c = 0; c < 4; c++) this.means[i * 4 + c] = -this.means[i * 4 + c];
    }
    const spread = new Float64Array(BONE_COUNT);
    for (let b = 0; b < BONE_COUNT; b++) {
      // Mean of 1 − |m · m̄| over the segments, against the first segment's mean as a reference.
      for (let s = 0; s < this.segments; s++) {
        const m = (s * BONE_COUNT + b) * 4;
        const r = b * 4;
        const dot = this.means[m] * this.means[r] + this.means[m + 1] * this.means[r + 1] + this.means[m + 2] * this.means[r + 2] + this.means[m + 3] * this.means[r + 3];
        spread[b] += 1 - Math.abs(dot);
      }
    }
    Array.from({ length: BONE_COUNT }, (_, b) => b)
      .sort((a, b) => spread[b] - spread[a] || a - b)
      .forEach((bone, i) => (this.boneOrder[i] = bone));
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
    let found = 0;
    const boxCount = Math.ceil(this.segments / SEGMENTS_PER_BOX);
    for (let box = 0; box < boxCount; box++) {
      if (box % BOXES_PER_GROUP === 0 && found === k) {
        const worst = outDistances[k - 1];
        if (this.lowerBound(this.groups, box / BOXES_PER_GROUP, query, weights, bones, worst) >= worst) {
          box += BOXES_PER_GROUP - 1;
          continue;
        }
      }
      const worst = found === k ? outDistances[k - 1] : Infinity;
      if (found === k && this.lowerBound(this.boxes, box, query, weights, bones, worst) >= worst) continue;
      const last = Math.min(this.segments, (box + 1) * SEGMENTS_PER_BOX);
      for (let s = box * SEGMENTS_PER_BOX; s < last; s++) {
        const limit = found === k ? outDistances[k - 1] : Infinity;
        let distance = 0;
        for (let i = 0; i < bones && distance < limit; i++) {
          const b = this.boneList[i];
          const m = (s * BONE_COUNT + b) * 4;
          const q = b * 4;
          const dot = query[q] * this.means[m] + query[q + 1] * this.means[m + 1] + query[q + 2] * this.means[m + 2] + query[q + 3] * this.means[m + 3];
          distance += weights[b] * (1 - Math.abs(dot));
        }
        if (distance >= limit) continue;
        // Insertion into the sorted candidate list.
        let at = found < k ? found++ : k - 1;
        while (at > 0 && outDistances[at - 1] > distance) {
          outDistances[at] = outDistances[at - 1];
          outSegments[at] = outSegments[at - 1];
          at--;
        }
        outDistances[at] = distance;
        outSegments[at] = s;
      }
    }
    return found;
  }

  /** Lower bound of D over the segments of box `box` of `boxes`, stopping once it reaches `limit`. */
  private lowerBound(boxes: Float32Array, box: number, query: Float32Array, weights: Float32Array, bones: number, limit: number): number {
    let bound = 0;
    for (let i = 0; i < bones && bound < limit; i++) {
      const b = this.boneList[i];
      const o = (box * BONE_COUNT + b) * 8;
      let plus = 0;
      let minus = 0;
      for (let c = 0; c < 4; c++) {
        const lo = boxes[o + c];
        const hi = boxes[o + 4 + c];
        const q = query[b * 4 + c];
        const dp = q < lo ? lo - q : q > hi ? q - hi : 0;
        const dm = -q < lo ? lo + q : -q > hi ? -q - hi : 0;
        plus += dp * dp;
        minus += dm * dm;
      }
      bound += (weights[b] * Math.min(plus, minus)) / 2;
    }
    return bound;
  }
}
