import { HORIZONTAL_TIME_CONSTANT_S } from './rootPlacement';

/** Time constants of the framing's width: it widens quickly (nobody leaves the view) and narrows slowly. */
export const SPREAD_GROW_TIME_CONSTANT_S = 0.25;
export const SPREAD_SHRINK_TIME_CONSTANT_S = 1.5;

/**
 * Where several people stand on screen. One person is centred on their own smoothed position
 * (RootPlacement); two or more share one centre, the smoothed mean of their positions, so each
 * stands where the sensor sees them relative to the others. `spread` is how far the farthest
 * of them stands from the middle of the view (metres, canonical), smoothed, for the framing.
 * Allocation-free.
 */
export class StageLayout {
  /** [x, z] the shared centre, canonical metres; valid while `shared`. */
  readonly centre = new Float64Array(2);
  /** True while two or more people share the centre. */
  shared = false;
  /** Smoothed distance of the farthest person from the middle of the view, metres. */
  spread = 0;

  /**
   * Follows the people's mean position (two or more people).
   *
   * @param from [x, z] to start from when the centre was not shared yet (the first person's own centre), so nothing jumps.
   */
  follow(meanX: number, meanZ: number, dtSeconds: number, from: ArrayLike<number>): void {
    if (!this.shared) {
      this.centre[0] = from[0];
      this.centre[1] = from[1];
      this.shared = true;
    }
    const k = 1 - Math.exp(-Math.min(Math.max(dtSeconds, 0), 1) / HORIZONTAL_TIME_CONSTANT_S);
    this.centre[0] += (meanX - this.centre[0]) * k;
    this.centre[1] += (meanZ - this.centre[1]) * k;
  }

  /** One person (or none) again: each is centred on their own. */
  release(): void {
    this.shared = false;
  }

  /** Moves `spread` towards the farthest person's distance from the middle (metres). */
  widenTo(target: number, dtSeconds: number): void {
    const tau = target > this.spread ? SPREAD_GROW_TIME_CONSTANT_S : SPREAD_SHRINK_TIME_CONSTANT_S;
    const dt = Math.min(Math.max(dtSeconds, 0), 1);
    this.spread += (Math.max(0, target) - this.spread) * (1 - Math.exp(-dt / tau));
  }
}
