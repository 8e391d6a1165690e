import type { SynthesisConfig } from './synthesisConfig';
import type { CanonicalObservation } from './toCanonical';

/** Person proportions as a filler needs them (BodyProportions provides them). */
export interface FillerProportions {
  /** [B×3] bone offsets scaled to the person, metres. */
  readonly offsets: Float32Array;
  /** Overall size relative to the canonical skeleton. */
  readonly scale: number;
}

/**
 * What fills the bones the sensor did not give reliably: the segment Synthesizer
 * (Synthesizer.ts, method.md §2.4) or the interim HoldFiller. SynthesisPipeline talks to this
 * interface only, so the filler is swapped in one place. Output buffers are owned by the filler
 * and rewritten by every step.
 */
export interface PoseFiller {
  /** [B×4] output local rotations, x,y,z,w. */
  readonly rotations: Float32Array;
  /** [3] output hips position, canonical metres. */
  readonly rootPosition: Float32Array;
  /** [B] SOURCE_SENSOR / SOURCE_REPLACED / SOURCE_NEVER_SENSED. */
  readonly boneSource: Uint8Array;
  /** Segment in use, or −1. */
  readonly segment: number;
  /**
   * One frame. `observation` comes from toCanonical with only the reliable joints used;
   * `reliableJoints` [15] is that mask; dt in seconds. `selection`, when given, is the same
   * joints smoothed more heavily, for choosing what fills the rest (SynthesisPipeline's
   * SELECTION_SMOOTHING). Allocates nothing.
   */
  step(observation: CanonicalObservation, reliableJoints: Uint8Array, proportions: FillerProportions, dt: number, selection?: CanonicalObservation): void;
  configure(config: Partial<SynthesisConfig>): void;
  reset(): void;
}
