import { Quaternion } from 'three';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';

/** Poses further apart than this (sensor ms) are not blended: the newest is shown at once. */
export const MAX_BLEND_GAP_MS = 250;

/**
 * Turns worker poses (~30 Hz, arriving with jitter) into a pose for every display frame (60 Hz).
 *
 * The display runs one sensor interval behind the newest pose: when a pose arrives, the pose on
 * screen at that moment becomes the blend's start, and over the next interval (the sensor time
 * between this pose and the previous one) the display moves to the new pose — rotations by
 * slerp, the root by lerp. Starting from what is on screen keeps the motion continuous when a
 * pose comes early or late. After the interval the newest pose is held until the next one.
 *
 * Layouts: root [3] metres, rotations [B×4] x,y,z,w (CANONICAL_BONES order). push() and
 * sample() allocate nothing.
 */
export class PoseInterpolator {
  private readonly fromRoot = new Float32Array(3);
  private readonly fromRotations = new Float32Array(BONE_COUNT * 4);
  private readonly toRoot = new Float32Array(3);
  private readonly toRotations = new Float32Array(BONE_COUNT * 4);
  private count = 0;
  private latestT = 0;
  private arrivedAt = 0;
  /** Length of the current blend, ms (0: no blend, show the newest pose). */
  private blendMs = 0;

  /** True once a pose was pushed. */
  get hasPose(): boolean {
    return this.count > 0;
  }

  /** Forgets every pose (a new avatar, a new connection). */
  reset(): void {
    this.count = 0;
    this.blendMs = 0;
  }

  /**
   * Adds the newest pose. Inputs are copied, not kept.
   *
   * @param t sensor time of the pose, ms.
   * @param arrivedAt performance.now() when it reached the main thread, ms.
   */
  push(rootPosition: ArrayLike<number>, rotations: ArrayLike<number>, t: number, arrivedAt: number): void {
    if (this.count === 0) {
      copy(rootPosition, this.toRoot, 3);
      copy(rotations, this.toRotations, BONE_COUNT * 4);
      this.fromRoot.set(this.toRoot);
      this.fromRotations.set(this.toRotations);
      this.blendMs = 0;
    } else {
      // The blend starts from what is on screen now.
      this.sample(arrivedAt, this.fromRoot, this.fromRotations);
      copy(rootPosition, this.toRoot, 3);
      copy(rotations, this.toRotations, BONE_COUNT * 4);
      const gap = t - this.latestT;
      this.blendMs = gap > 0 && gap <= MAX_BLEND_GAP_MS ? gap : 0;
    }
    this.latestT = t;
    this.arrivedAt = arrivedAt;
    this.count++;
  }

  /**
   * The pose to show at `now` (performance.now() ms). `outRoot` and `outRotations` may be the
   * interpolator's own buffers only through push(); callers pass their own.
   *
   * @returns false when no pose was pushed yet (outputs untouched).
   */
  sample(now: number, outRoot: Float32Array, outRotations: Float32Array): boolean {
    if (this.count === 0) return false;
    const alpha = this.blendFactor(now);
    if (alpha >= 1) {
      if (outRoot !== this.toRoot) outRoot.set(this.toRoot);
      if (outRotations !== this.toRotations) outRotations.set(this.toRotations);
      return true;
    }
    for (let c = 0; c < 3; c++) outRoot[c] = this.fromRoot[c] + (this.toRoot[c] - this.fromRoot[c]) * alpha;
    for (let b = 0; b < BONE_COUNT; b++) {
      // slerpFlat takes the shorter arc (q and −q are the same rotation) and writes in place.
      // (three types its arguments as number[]; typed arrays work the same.)
      Quaternion.slerpFlat(outRotations as unknown as number[], b * 4, this.fromRotations as unknown as number[], b * 4, this.toRotations as unknown as number[], b * 4, alpha);
    }
    return true;
  }

  /** How far the display is from the blend's start (0) to the newest pose (1) at `now`. */
  blendFactor(now: number): number {
    if (this.count === 0) return 0;
    if (this.blendMs <= 0) return 1;
    const alpha = (now - this.arrivedAt) / this.blendMs;
    return alpha <= 0 ? 0 : alpha >= 1 ? 1 : alpha;
  }
}

function copy(source: ArrayLike<number>, target: Float32Array, length: number): void {
  for (let i = 0; i < length; i++) target[i] = source[i];
}
