/**
 * npm run eval:heldout -- [--json] [--filler segments|hold] [--option NAME=VALUE ...] [--seed-base N] [--scenarios A,B]
 * Builds (or reuses) an evaluation database without the held-out clips 29_03, 14_25, 14_31 and
 * 16_15, simulates each of them in every scenario (clean, occlusion, interference,
 * backwards-legs, jumps, swap, mixed, privacy; fixed seeds; up to 25 s each), runs the
 * evaluation on each scenario's recordings and prints a per-scenario table. Everything
 * generated is cached in node_modules/.cache/hoten/.
 *   --option NAME=VALUE  a reliability threshold (src/synthesis/reliability/reliabilityOptions.ts),
 *                        for measuring a threshold's effect (docs/reliability.md)
 *   --seed-base N        other recordings of the same clips (the report uses 1000; tuning used others)
 *   --scenarios A,B      only these scenarios
 * With --json: one object {"database": FILE, "scenarios": {name: {synthesis, raw, hold, rest}},
 * "reliabilityMs": {name: {median, p99}}, "recordings": {name: [{file, frames}]}} on stdout;
 * progress on stderr.
 */
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { HELD_OUT_SCENARIOS, HELD_OUT_SEED_BASE, runHeldOut } from '../src/evaluation/heldoutEvaluation';
import { formatHeldOutTable } from '../src/evaluation/heldoutTable';
import { isInputError } from '../src/evaluation/evaluationCommand';
import { DEFAULT_RELIABILITY_OPTIONS, type ReliabilityOptions } from '../src/synthesis/reliability/reliabilityOptions';
import { DEFAULT_BVH_FOLDER, REPO_ROOT } from './repoPaths';

function fail(message: string): never {
  process.stderr.write(`eval:heldout: ${message}\n`);
  process.exit(2);
}

let values: { json?: boolean; filler?: string; option?: string[]; 'seed-base'?: string; scenarios?: string; help?: boolean };
try {
  ({ values } = parseArgs({
    options: {
      json: { type: 'boolean' },
      filler: { type: 'string' },
      option: { type: 'string', multiple: true },
      'seed-base': { type: 'string' },
      scenarios: { type: 'string' },
      help: { type: 'boolean' },
    },
    strict: true,
  }));
} catch (error) {
  fail((error as Error).message);
}
if (values.help) {
  process.stdout.write('usage: npm run eval:heldout -- [--json] [--filler segments|hold] [--option NAME=VALUE ...] [--seed-base N] [--scenarios A,B]\n');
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
const scenarios = values.scenarios ? values.scenarios.split(',') : HELD_OUT_SCENARIOS;
for (const scenario of scenarios) if (!HELD_OUT_SCENARIOS.includes(scenario)) fail(`--scenarios: unknown scenario ${scenario}; use ${HELD_OUT_SCENARIOS.join(', ')}`);

const started = performance.now();
try {
  const result = await runHeldOut(
    { repoRoot: REPO_ROOT, bvhFolder: DEFAULT_BVH_FOLDER, cacheFolder: resolve(REPO_ROOT, 'node_modules/.cache/hoten') },
    { filler, reliability, seedBase, scenarios },
    (line) => process.stderr.write(line + '\n'),
  );
  if (values.json) {
    const byScenario: Record<string, unknown> = {};
    const recordings: Record<string, unknown> = {};
    for (const [name, report] of Object.entries(result.scenarios)) {
      byScenario[name] = report.methods;
      recordings[name] = report.perRecording.map((recording) => ({ file: recording.file, frames: recording.frames }));
    }
    process.stdout.write(JSON.stringify({ database: result.database, scenarios: byScenario, reliabilityMs: result.reliabilityMs, recordings }) + '\n');
  } else {
    process.stdout.write(formatHeldOutTable(result.scenarios, result.reliabilityMs));
  }
  process.stderr.write(`eval:heldout: done in ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
} catch (error) {
  if (isInputError(error)) fail(error.message);
  throw error;
}
