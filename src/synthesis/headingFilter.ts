import { BONE_INDEX } from '../skeleton/canonicalSkeleton';
import type { DatabaseFrames } from './databaseFrames';
import type { CanonicalObservation } from './toCanonical';

/** Cutoff of the low-pass on a heading sensed from the shoulders alone, Hz. */
export const HEADING_CUTOFF = 1.5;

/**
 * One step of a first-order low-pass (cutoff Hz, dt seconds) from `filtered` towards `heading`,
 * radians, the short way round: the result moves 1 − e^(−2π·cutoff·dt) of the wrapped difference.
 */
export function lowPassHeading(filtered: number, heading: number, cutoff: number, dt: number): number {
  const alpha = 1 - Math.exp(-2 * Math.PI * cutoff * dt);
  return filtered + Math.atan2(Math.sin(heading - filtered), Math.cos(heading - filtered)) * alpha;
}

/**
 * The heading the segment's hips are turned to each frame (radians, 0 faces +z):
 *  - the sensed heading when the hips are sensed;
 *  - a heading from the shoulder line only (privacy mode), low-passed at HEADING_CUTOFF: its
 *    36 cm baseline would turn the segment's hips, 18 cm wide, with its noise;
 *  - else the output's heading, turned on as the segment turns while it plays on.
 * Remembers the output's heading between frames. Allocates nothing.
 */
export class HeadingFilter {
  private readonly frames: DatabaseFrames;
  private output = 0;
  private filtered = 0;
  private known = false;

  constructor(frames: DatabaseFrames) {
    this.frames = frames;
  }

  /** Heading of the output's hips after the last step, radians. */
  get outputHeading(): number {
    return this.output;
  }

  /** Forgets the sensed heading (a new user); the next one sensed is taken at once. The output heading is kept. */
  reset(): void {
    this.known = false;
  }

  /**
   * The heading for this frame's segment hips. `databaseHeading`: the heading of the hips in
   * the database frame played now; `previousFrame`: the frame played the step before when the
   * segment plays on, else −1. dt in seconds.
   */
  wanted(observation: CanonicalObservation, databaseHeading: number, previousFrame: number, dt: number): number {
    if (observation.headingSensed && observation.boneSensed[BONE_INDEX.hips]) return observation.heading;
    if (observation.headingSensed) {
      if (!this.known) this.filtered = observation.heading;
      this.filtered = lowPassHeading(this.filtered, observation.heading, HEADING_CUTOFF, dt);
      return this.filtered;
    }
    if (previousFrame >= 0) return this.output + (databaseHeading - this.frames.heading(previousFrame));
    return this.output;
  }

  /**
   * After the step: the output's hips heading (radians). After a frame with the hips sensed the
   * low-pass goes on from the output's heading, so a switch to the shoulders alone turns
   * smoothly; after one with no heading sensed, the next sensed heading is taken at once.
   */
  follow(observation: CanonicalObservation, outputHeading: number): void {
    this.output = outputHeading;
    this.known = observation.headingSensed;
    if (!observation.headingSensed || observation.boneSensed[BONE_INDEX.hips]) this.filtered = outputHeading;
  }
}
