/** What the page may change about the synthesis while it runs (worker `configure`, SynthesisPipeline.configure). */
export interface SynthesisConfig {
  /** Privacy mode: only head and arm joints are expected; the body is synthesized. */
  privacy: boolean;
  /** Number of candidate segments from the k-nearest-neighbour search. */
  k: number;
  /** Half-life of the inertialization offset decay, seconds. */
  halfLife: number;
}

/**
 * Defaults. Half-life 0.15 s, measured with npm run eval:heldout (seed base 1000): against 0.1 s
 * it lowers the mixed-scenario filled error from 118.5 to 100.9 mm and privacy jitter from 1.53 to
 * 1.48 × the truth's; 0.2 s gains nothing more.
 */
export const DEFAULT_SYNTHESIS_CONFIG: Readonly<SynthesisConfig> = Object.freeze({ privacy: false, k: 10, halfLife: 0.15 });
