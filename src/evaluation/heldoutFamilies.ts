import type { RecordedFrame } from '../recording/recordingTypes';
import { createRng, deriveSeed } from '../math/rng';
import { SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { applyVariedEpisode, planVariedEpisodes, type VariedFamily } from '../simulation/failures/variedFailures';

/**
 * Held-out failure families (src/simulation/failures/variedFailures.ts) as scenarios of
 * `npm run eval:heldout -- --families`: failure geometry drawn per event, in shapes the
 * reliability cues were not tuned on, laid over the clean held-out recording of the same clip,
 * profile and seed base (its noisy report plus the failure's displacement of the truth). Every
 * joint the failure moves by at least MOVED_MM is listed in truth.corrupt (a ramp's first, smaller
 * steps are applied but not listed). The scenarios' seeds
 * are seedBase + FAMILY_SEED_OFFSET + clip index, each family drawing from its own stream.
 */
export interface FamilyScenario {
  readonly families: readonly VariedFamily[];
  /** Gap between episodes, seconds [min, max]. */
  readonly gapSeconds: readonly [number, number];
}

export const FAMILY_SCENARIOS: Readonly<Record<string, FamilyScenario>> = Object.freeze({
  'family-jumps': { families: ['jump'], gapSeconds: [0.4, 1.5] },
  'family-reversed': { families: ['reversed'], gapSeconds: [1, 2.5] },
  'family-thrown-back': { families: ['thrownBack'], gapSeconds: [1, 2.5] },
  'family-lifted': { families: ['lifted'], gapSeconds: [1, 2.5] },
  'family-crossed': { families: ['crossed'], gapSeconds: [1, 2.5] },
  'family-mixed': { families: ['jump', 'reversed', 'thrownBack', 'lifted', 'crossed'], gapSeconds: [1.5, 4] },
});

/** The family scenarios, in report order. */
export const FAMILY_SCENARIO_NAMES: readonly string[] = Object.freeze(Object.keys(FAMILY_SCENARIOS));
/** A joint moved at least this far by a family's failure is corrupt, mm (as the simulator labels its own). */
export const MOVED_MM = 20;
/** Seeds of the family scenarios start here above the seed base (clear of the simulator's scenarios). */
export const FAMILY_SEED_OFFSET = 500;

export function isFamilyScenario(name: string): boolean {
  return Object.hasOwn(FAMILY_SCENARIOS, name);
}

/**
 * Lays the failures of family scenario `name` over the frames of a clean recording with truth
 * (first user of each frame), in place: reported positions moved, truth.corrupt extended.
 * Deterministic in `seed`. Positions are rounded to 0.1 mm as the simulator writes them.
 */
export function applyFamilyScenario(name: string, frames: RecordedFrame[], seed: number, fps: number): void {
  const scenario = FAMILY_SCENARIOS[name];
  if (scenario === undefined) throw new RangeError(`unknown family scenario ${name}; use ${FAMILY_SCENARIO_NAMES.join(', ')}`);
  const episodes = planVariedEpisodes(scenario.families, createRng(deriveSeed(seed, name)), frames.length, fps, scenario.gapSeconds);
  const truth = new Float64Array(SENSOR_JOINT_COUNT * 3);
  const reported = new Float64Array(SENSOR_JOINT_COUNT * 3);
  const before = new Float64Array(SENSOR_JOINT_COUNT * 3);
  for (let f = 0; f < frames.length; f++) {
    const user = frames[f].users[0];
    if (user === undefined || !user.truth) continue;
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const joint = user.joints[j];
      for (let a = 0; a < 3; a++) {
        truth[j * 3 + a] = user.truth.positions[j][a];
        reported[j * 3 + a] = joint ? joint[a] : 0;
      }
    }
    before.set(reported);
    for (const episode of episodes) {
      const i = f - episode.start;
      if (i >= 0 && i < episode.frames) applyVariedEpisode(episode, i, truth, reported);
    }
    const corrupt = new Set<number>(user.truth.corrupt);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const joint = user.joints[j];
      if (!joint) continue;
      const moved = Math.hypot(reported[j * 3] - before[j * 3], reported[j * 3 + 1] - before[j * 3 + 1], reported[j * 3 + 2] - before[j * 3 + 2]);
      if (moved === 0) continue;
      for (let a = 0; a < 3; a++) joint[a] = Math.round(reported[j * 3 + a] * 10) / 10;
      if (moved >= MOVED_MM) corrupt.add(j);
    }
    user.truth.corrupt = [...corrupt].sort((x, y) => x - y);
  }
}
