/**
 * The simulator's failure scenarios. Every scenario has the ordinary sensor noise; the
 * failures it adds are planned by planEpisodes (rates and magnitudes are documented there).
 */
export const SCENARIO_NAMES = [
  'clean',
  'occlusion',
  'long-occlusion',
  'interference',
  'backwards-legs',
  'jumps',
  'swap',
  'mixed',
  'privacy',
  'privacy-arm-failures',
] as const;

export type ScenarioName = (typeof SCENARIO_NAMES)[number];

/** One line per scenario, for --help and the header. */
export const SCENARIO_DESCRIPTIONS: Readonly<Record<ScenarioName, string>> = Object.freeze({
  clean: 'noise only',
  occlusion: 'one limb (arm or leg, by seed) occluded in 1–3 s episodes, alternating lost (pc 0, frozen) and inferred (pc 0.5, drifting)',
  'long-occlusion': 'one arm (by seed) lost at pc 0 in 3–5 s episodes',
  interference: 'an arm merged into the hip/torso at pc 1 in 1–2 s episodes',
  'backwards-legs': 'knees bent the wrong way at pc 1 in 0.7–2 s episodes',
  jumps: 'one joint jumps 20–40 cm for 2–6 frames at pc 1',
  swap: 'left/right arms or legs swapped for 0.3–1 s',
  mixed: 'all failures interleaved, about 15% of frames corrupted',
  privacy: 'noise only; hips, torso, knees and feet not sent (null)',
  'privacy-arm-failures': 'privacy, with the failures of the arms and head interleaved (occlusion, interference, jumps, swap of the arms), about 10% of frames',
});

/** The scenarios that send only the joints privacy lets through (hips, torso, knees and feet null). */
export function isPrivacyScenario(scenario: ScenarioName): boolean {
  return scenario === 'privacy' || scenario === 'privacy-arm-failures';
}

/** Type guard for scenario names given as text (CLI). */
export function isScenarioName(name: string): name is ScenarioName {
  return (SCENARIO_NAMES as readonly string[]).includes(name);
}
