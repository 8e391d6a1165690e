import { Quaternion } from 'three';
import { BONE_COUNT } from '../skeleton/canonicalSkeleton';

/** Poses further apart than this (sensor ms) are not taken as one motion: the newest is held as it is. */
export const MAX_BLEND_GAP_MS = 250;

/** How far past the newest pose the display may carry its motion, in sensor intervals. */
export const MAX_LEAD = 1;

/**
 * Poses further apart than MAX_BLEND_GAP_MS but at most this far (ms) come from a slow source
 * (the camera source's estimator: 1–2 poses a second without a GPU): carrying such a step on
 * for a whole interval would overshoot by a second's motion, so the display eases from the pose
 * on screen to the newest over the interval instead (one interval late, but smooth).
 */
export const MAX_EASE_GAP_MS = 1500;

/**
 * Turns worker poses (~30 Hz, arriving with jitter) into a pose for every display frame
 * (60 Hz) without holding the newest pose back: a pose is shown as it is the moment it
 * arrives, and the display frames until the next one continue its motion, the step from the
 * previous pose to the newest carried on for the time since its arrival (rotations by slerp
 * past 1, the root linearly). At a steady speed the next pose arrives where the display has got
 * to, so the motion looks continuous at 60 Hz; after MAX_LEAD of a sensor interval without a
 * new pose the display holds, so a stall never runs away. The first pose, and one after a gap
 * longer than MAX_BLEND_GAP_MS, are held as they are.
 *
 * (Blending from the previous pose to the newest over the interval after the newest arrives
 * looks the same at a steady speed, but shows every pose one sensor interval late.)
 *
 * Layouts: root [3] metres, rotations [B×4] x,y,z,w (CANONICAL_BONES order). push() and
 * sample() allocate nothing.
 */
export class PoseInterpolator {
  private readonly previousRoot = new Float32Array(3);
  private readonly previousRotations = new Float32Array(BONE_COUNT * 4);
  private readonly latestRoot = new Float32Array(3);
  private readonly latestRotations = new Float32Array(BONE_COUNT * 4);
  private count = 0;
  private latestT = 0;
  private arrivedAt = 0;
  /** Sensor time from the previous pose to the newest, ms (0: no motion to continue). */
  private stepMs = 0;
  /** 'carry': continue the last step past the newest pose; 'ease': move from the pose shown at arrival to the newest. */
  private mode: 'carry' | 'ease' = 'carry';

  /** True once a pose was pushed. */
  get hasPose(): boolean {
    return this.count > 0;
  }

  /** Forgets every pose (a new avatar, a new connection). */
  reset(): void {
    this.count = 0;
    this.stepMs = 0;
  }

  /**
   * Adds the newest pose. Inputs are copied, not kept.
   *
   * @param t sensor time of the pose, ms.
   * @param arrivedAt performance.now() when it reached the main thread, ms.
   */
  push(rootPosition: ArrayLike<number>, rotations: ArrayLike<number>, t: number, arrivedAt: number): void {
    const gap = t - this.latestT;
    const continuous = this.count > 0 && gap > 0;
    if (continuous && gap > MAX_BLEND_GAP_MS && gap <= MAX_EASE_GAP_MS) {
      // The pose on screen now is where the ease starts.
      this.sample(arrivedAt, this.previousRoot, this.previousRotations);
      this.mode = 'ease';
      this.stepMs = gap;
    } else {
      this.previousRoot.set(this.latestRoot);
      this.previousRotations.set(this.latestRotations);
      this.mode = 'carry';
      this.stepMs = continuous && gap <= MAX_BLEND_GAP_MS ? gap : 0;
    }
    copy(rootPosition, this.latestRoot, 3);
    copy(rotations, this.latestRotations, BONE_COUNT * 4);
    this.latestT = t;
    this.arrivedAt = arrivedAt;
    this.count++;
  }

  /**
   * The pose to show at `now` (performance.now() ms), written to the caller's buffers.
   *
   * @returns false when no pose was pushed yet (outputs untouched).
   */
  sample(now: number, outRoot: Float32Array, outRotations: Float32Array): boolean {
    if (this.count === 0) return false;
    if (this.mode === 'ease' && this.stepMs > 0) {
      const u = Math.min(1, Math.max(0, (now - this.arrivedAt) / this.stepMs));
      for (let c = 0; c < 3; c++) outRoot[c] = this.previousRoot[c] + (this.latestRoot[c] - this.previousRoot[c]) * u;
      for (let b = 0; b < BONE_COUNT; b++) Quaternion.slerpFlat(outRotations as unknown as number[], b * 4, this.previousRotations as unknown as number[], b * 4, this.latestRotations as unknown as number[], b * 4, u);
      return true;
    }
    const lead = this.lead(now);
    if (lead === 0) {
      outRoot.set(this.latestRoot);
      outRotations.set(this.latestRotations);
      return true;
    }
    for (let c = 0; c < 3; c++) outRoot[c] = this.latestRoot[c] + (this.latestRoot[c] - this.previousRoot[c]) * lead;
    for (let b = 0; b < BONE_COUNT; b++) {
      // slerpFlat takes the shorter arc (q and −q are the same rotation), extrapolates for t > 1
      // and writes in place. (three types its arguments as number[]; typed arrays work the same.)
      Quaternion.slerpFlat(outRotations as unknown as number[], b * 4, this.previousRotations as unknown as number[], b * 4, this.latestRotations as unknown as number[], b * 4, 1 + lead);
    }
    return true;
  }

  /** How far past the newest pose the display is at `now`, in steps of the last sensor interval: 0 … MAX_LEAD. */
  lead(now: number): number {
    if (this.count === 0 || this.stepMs <= 0 || this.mode === 'ease') return 0;
    const lead = (now - this.arrivedAt) / this.stepMs;
    return lead <= 0 ? 0 : lead >= MAX_LEAD ? MAX_LEAD : lead;
  }
}

function copy(source: ArrayLike<number>, target: Float32Array, length: number): void {
  for (let i = 0; i < length; i++) target[i] = source[i];
}
