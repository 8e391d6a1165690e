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
 * box, a segment's sum stops as soon as it exceeds the K-th best. The means are decoded once
 * at construction (segments × B × 4 floats); the search allocates nothing.
 */
export class SegmentSearch {
  readonly segments: number;
  /** Decoded means [segments × B × 4], hemisphere w ≥ 0. */
  readonly means: Float32Array;
  private readonly boxes: Float32Array;
  private readonly boneList = new Int32Array(BONE_COUNT);

  constructor(database: SegmentDatabase) {
    this.segments = database.segments;
    this.boxes = database.segmentBoxes;
    this.means = new Float32Array(database.segments * BONE_COUNT * 4);
    for (let i = 0; i < database.segments * BONE_COUNT; i++) {
      decodeRotation(database.segmentMeans, i * ROTATION_BYTES, this.means, i * 4);
      if (this.means[i * 4 + 3] < 0) for (let c = 0; c < 4; c++) this.means[i * 4 + c] = -this.means[i * 4 + c];
    }
  }

  /**
   * The k segments nearest to `query` ([B×4] body-space rotations) over the bones with
   * mask[b] = 1, weighted by weights[b]. Writes segment indices and distances, nearest
   * first, into outSegments / outDistances (length ≥ k) and returns how many were found.
   */
  nearest(query: Float32Array, mask: Uint8Array, weights: Float32Array, k: number, outSegments: Int32Array, outDistances: Float64Array): number {
    let bones = 0;
    for (let b = 0; b < BONE_COUNT; b++) if (mask[b] && weights[b] > 0) this.boneList[bones++] = b;
    let found = 0;
    const boxCount = Math.ceil(this.segments / SEGMENTS_PER_BOX);
    for (let box = 0; box < boxCount; box++) {
      const worst = found === k ? outDistances[k - 1] : Infinity;
      if (found === k && this.boxLowerBound(box, query, weights, bones, worst) >= worst) continue;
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

  /** Lower bound of D over the segments of `box`, stopping once it reaches `limit`. */
  private boxLowerBound(box: number, query: Float32Array, weights: Float32Array, bones: number, limit: number): number {
    let bound = 0;
    for (let i = 0; i < bones && bound < limit; i++) {
      const b = this.boneList[i];
      const o = (box * BONE_COUNT + b) * 8;
      let plus = 0;
      let minus = 0;
      for (let c = 0; c < 4; c++) {
        const lo = this.boxes[o + c];
        const hi = this.boxes[o + 4 + c];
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
