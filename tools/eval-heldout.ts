/**
 * npm run eval:heldout -- [--json] [--filler segments|hold] [--option NAME=VALUE ...] [--seed-base N] [--scenarios A,B]
 *                         [--profile NAME|all] [--without-truth] [--families]
 * Builds (or reuses) an evaluation database without the held-out clips 29_03, 14_25, 14_31 and
 * 16_15, simulates each of them in every scenario (clean, occlusion, interference,
 * backwards-legs, jumps, swap, mixed, privacy, privacy-arm-failures; fixed seeds; up to 25 s each), runs the
 * evaluation on each scenario's recordings and prints a per-scenario table. Everything
 * generated is cached in node_modules/.cache/hoten/.
 *   --option NAME=VALUE  a reliability threshold (src/synthesis/reliability/reliabilityOptions.ts),
 *                        for measuring a threshold's effect (docs/reliability.md)
 *   --seed-base N        other recordings of the same clips (the report uses 1000; tuning used others)
 *   --scenarios A,B      only these scenarios
 *   --profile NAME|all   the sensor profile simulated (docs/sensor-profiles.md; default nite2), or
 *                        every profile: one table per profile, then a summary row per profile and scenario
 *   --families           the held-out failure families instead of the scenarios (src/evaluation/heldoutFamilies.ts:
 *                        family-jumps, family-reversed, family-thrown-back, family-lifted, family-crossed,
 *                        family-mixed; each laid over the clean recordings); they may also be named in --scenarios
 *   --without-truth      simulate the recordings without truth and evaluate them as real takes
 *                        (eval --without-truth): rejection per joint, longest rejection, sensor deviation
 * With --json: one object {"database": FILE, "scenarios": {name: {synthesis, raw, hold, rest}},
 * "reliabilityMs": {name: {median, p99}}, "lagFrames": {name: frames}, "recordings": {name: [{file, frames}]}} on stdout
 * (with "profile": NAME for a profile other than nite2); for --profile all
 * {"database": FILE, "profiles": {NAME: {"scenarios", "reliabilityMs", "lagFrames", "recordings"}}};
 * progress on stderr.
 */
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import type { EvaluationReport } from '../src/evaluation/evaluationReport';
import { FAMILY_SCENARIO_NAMES } from '../src/evaluation/heldoutFamilies';
import { HELD_OUT_SCENARIOS, HELD_OUT_SEED_BASE, runHeldOut, type HeldOutProfileResult } from '../src/evaluation/heldoutEvaluation';
import { formatHeldOutTable, formatHeldOutTakeTable, formatProfileSummary } from '../src/evaluation/heldoutTable';
import { isInputError } from '../src/evaluation/evaluationCommand';
import { DEFAULT_SENSOR_PROFILE, isSensorProfileName, SENSOR_PROFILE_NAMES, type SensorProfileName } from '../src/simulation/sensorProfiles';
import { DEFAULT_RELIABILITY_OPTIONS, type ReliabilityOptions } from '../src/synthesis/reliability/reliabilityOptions';
import { DEFAULT_BVH_FOLDER, REPO_ROOT } from './repoPaths';

function fail(message: string): never {
  process.stderr.write(`eval:heldout: ${message}\n`);
  process.exit(2);
}

let values: { json?: boolean; filler?: string; option?: string[]; 'seed-base'?: string; scenarios?: string; profile?: string; 'without-truth'?: boolean; families?: boolean; help?: boolean };
try {
  ({ values } = parseArgs({
    options: {
      json: { type: 'boolean' },
      filler: { type: 'string' },
      option: { type: 'string', multiple: true },
      'seed-base': { type: 'string' },
      scenarios: { type: 'string' },
      profile: { type: 'string' },
      'without-truth': { type: 'boolean' },
      families: { type: 'boolean' },
      help: { type: 'boolean' },
    },
    strict: true,
  }));
} catch (error) {
  fail((error as Error).message);
}
if (values.help) {
  process.stdout.write('usage: npm run eval:heldout -- [--json] [--filler segments|hold] [--option NAME=VALUE ...] [--seed-base N] [--scenarios A,B] [--profile NAME|all] [--without-truth] [--families]\n');
  process.exit(0);
}
const filler = values.filler ?? 'segments';
if (filler !== 'segments' && filler !== 'hold') fail(`--filler ${filler}: expected segments or hold`);
const reliability: Partial<ReliabilityOptions> = {};
for (const option of values.option ?? []) {
  const match = /^([A-Za-z]+)=(-?\d+(?:\.\d+)?)$/.exec(option);
  if (!match || !(match[1] in DEFAULT_RELIABILITY_OPTIONS)) fail(`--option ${option}: expected NAME=NUMBER with NAME one of ${Object.keys(DEFAULT_RELIABILITY_OPTIONS).join(', ')}`);
  reliability[match[1] as keyof ReliabilityOptions] = Number(match[2]);
}
const seedBase = values['seed-base'] === undefined ? HELD_OUT_SEED_BASE : Number(values['seed-base']);
if (!(Number.isInteger(seedBase) && seedBase >= 0 && seedBase < 2 ** 31)) fail(`--seed-base ${values['seed-base']}: expected a whole number`);
const knownScenarios = [...HELD_OUT_SCENARIOS, ...FAMILY_SCENARIO_NAMES];
const scenarios = values.scenarios ? values.scenarios.split(',') : values.families ? FAMILY_SCENARIO_NAMES : HELD_OUT_SCENARIOS;
for (const scenario of scenarios) if (!knownScenarios.includes(scenario)) fail(`--scenarios: unknown scenario ${scenario}; use ${knownScenarios.join(', ')}`);
if (values['without-truth'] && scenarios.some((scenario) => FAMILY_SCENARIO_NAMES.includes(scenario))) fail('the family scenarios need truth: leave out --without-truth');
const profileArg = values.profile ?? DEFAULT_SENSOR_PROFILE;
if (profileArg !== 'all' && !isSensorProfileName(profileArg)) fail(`--profile ${profileArg}: unknown sensor profile; use all or one of ${SENSOR_PROFILE_NAMES.join(', ')}`);
const profiles: readonly SensorProfileName[] = profileArg === 'all' ? SENSOR_PROFILE_NAMES : [profileArg as SensorProfileName];
const withoutTruth = values['without-truth'] ?? false;

/** The JSON of one profile: its reports' pooled methods per scenario, the reliability times, the recordings. */
function profileJson(result: HeldOutProfileResult): { scenarios: Record<string, unknown>; reliabilityMs: HeldOutProfileResult['reliabilityMs']; lagFrames: HeldOutProfileResult['lagFrames']; recordings: Record<string, unknown> } {
  const byScenario: Record<string, unknown> = {};
  const recordings: Record<string, unknown> = {};
  for (const [name, report] of Object.entries(result.scenarios)) {
    byScenario[name] = report.methods;
    recordings[name] = report.perRecording.map((recording) => ({ file: recording.file, frames: recording.frames }));
  }
  return { scenarios: byScenario, reliabilityMs: result.reliabilityMs, lagFrames: result.lagFrames, recordings };
}

const started = performance.now();
try {
  const result = await runHeldOut(
    { repoRoot: REPO_ROOT, bvhFolder: DEFAULT_BVH_FOLDER, cacheFolder: resolve(REPO_ROOT, 'node_modules/.cache/hoten') },
    { filler, reliability, seedBase, scenarios, profiles, withoutTruth },
    (line) => process.stderr.write(line + '\n'),
  );
  const results = profiles.map((profile) => [profile, result.profiles[profile]!] as const);
  if (values.json) {
    if (profileArg === 'all') {
      process.stdout.write(JSON.stringify({ database: result.database, profiles: Object.fromEntries(results.map(([profile, profileResult]) => [profile, profileJson(profileResult)])) }) + '\n');
    } else {
      const profile = profileArg === DEFAULT_SENSOR_PROFILE ? {} : { profile: profileArg };
      process.stdout.write(JSON.stringify({ database: result.database, ...profile, ...profileJson(results[0][1]) }) + '\n');
    }
  } else {
    const table = (profileResult: HeldOutProfileResult): string => (withoutTruth ? formatHeldOutTakeTable(profileResult.scenarios) : formatHeldOutTable(profileResult.scenarios, profileResult.reliabilityMs, profileResult.lagFrames));
    if (results.length === 1 && profileArg === DEFAULT_SENSOR_PROFILE) {
      process.stdout.write(table(results[0][1]));
    } else {
      for (const [profile, profileResult] of results) process.stdout.write(`profile ${profile}:\n${table(profileResult)}\n`);
      const summary: Record<string, Record<string, EvaluationReport>> = Object.fromEntries(results.map(([profile, profileResult]) => [profile, profileResult.scenarios]));
      const lags = Object.fromEntries(results.map(([profile, profileResult]) => [profile, profileResult.lagFrames]));
      process.stdout.write(`summary:\n${formatProfileSummary(summary, withoutTruth, lags)}`);
    }
  }
  process.stderr.write(`eval:heldout: done in ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
} catch (error) {
  if (isInputError(error)) fail(error.message);
  throw error;
}
