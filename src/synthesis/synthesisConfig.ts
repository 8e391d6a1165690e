/** What the page may change about the synthesis while it runs (worker `configure`, SynthesisPipeline.configure). */
export interface SynthesisConfig {
  /** Privacy mode: only head and arm joints are expected; the body is synthesized. */
  privacy: boolean;
  /** Number of candidate segments from the k-nearest-neighbour search. */
  k: number;
  /** Half-life of the inertialization offset decay, seconds. */
  halfLife: number;
}

/** Defaults. The half-life was chosen with npm run eval:heldout (docs/evaluation.md, "Tuning"). */
export const DEFAULT_SYNTHESIS_CONFIG: Readonly<SynthesisConfig> = Object.freeze({ privacy: false, k: 10, halfLife: 0.15 });

/**
 * Longest frame interval still treated as continuous motion, seconds; a longer gap counts as
 * one frame. A sensor runs at 30 fps, but the camera source's pose estimator delivers 1–2
 * poses a second on a computer without a GPU: its frames are 0.5–1 s apart and are real
 * motion, which the cues and the segment playback must take at their real interval.
 */
export const MAX_DT = 1.5;

/** Largest K: the Synthesizer's candidate buffers hold this many segments. */
export const MAX_K = 64;
/** Longest half-life, seconds: past 2 s a switch of source is still visible seconds later. */
export const MAX_HALF_LIFE = 2;

/** What a valid value of each key is, in words (for error messages). */
export const SYNTHESIS_CONFIG_RANGES: Readonly<Record<keyof SynthesisConfig, string>> = Object.freeze({
  privacy: 'true or false',
  k: `a whole number from 1 to ${MAX_K}`,
  halfLife: `seconds in (0, ${MAX_HALF_LIFE}]`,
});

/** Whether `value` is a valid value of config key `key` (SYNTHESIS_CONFIG_RANGES says which are). */
export function isValidConfigValue(key: keyof SynthesisConfig, value: unknown): boolean {
  switch (key) {
    case 'privacy':
      return typeof value === 'boolean';
    case 'k':
      return Number.isInteger(value) && (value as number) >= 1 && (value as number) <= MAX_K;
    case 'halfLife':
      return typeof value === 'number' && value > 0 && value <= MAX_HALF_LIFE;
  }
}
