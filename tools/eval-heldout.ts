/**
 * npm run eval:heldout -- [--json] [--filler segments|hold]
 * Builds (or reuses) an evaluation database without the held-out clips 29_03, 14_25, 14_31 and
 * 16_15, simulates each of them in every scenario (clean, occlusion, interference,
 * backwards-legs, jumps, swap, mixed, privacy; fixed seeds; up to 25 s each), runs the
 * evaluation on each scenario's recordings and prints a per-scenario table. Everything
 * generated is cached in node_modules/.cache/hoten/. With --json: one object
 * {"database": FILE, "scenarios": {name: {synthesis, raw, hold, rest}}, "reliabilityMs": {name: {median, p99}},
 *  "recordings": {name: [{file, frames}]}}
 * on stdout; progress on stderr.
 */
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { runHeldOut } from '../src/evaluation/heldoutEvaluation';
import { formatHeldOutTable } from '../src/evaluation/heldoutTable';
import { isInputError } from '../src/evaluation/evaluationCommand';
import { DEFAULT_BVH_FOLDER, REPO_ROOT } from './repoPaths';

function fail(message: string): never {
  process.stderr.write(`eval:heldout: ${message}\n`);
  process.exit(2);
}

let values: { json?: boolean; filler?: string; help?: boolean };
try {
  ({ values } = parseArgs({ options: { json: { type: 'boolean' }, filler: { type: 'string' }, help: { type: 'boolean' } }, strict: true }));
} catch (error) {
  fail((error as Error).message);
}
if (values.help) {
  process.stdout.write('usage: npm run eval:heldout -- [--json] [--filler segments|hold]\n');
  process.exit(0);
}
const filler = values.filler ?? 'segments';
if (filler !== 'segments' && filler !== 'hold') fail(`--filler ${filler}: expected segments or hold`);

const started = performance.now();
try {
  const result = await runHeldOut(
    { repoRoot: REPO_ROOT, bvhFolder: DEFAULT_BVH_FOLDER, cacheFolder: resolve(REPO_ROOT, 'node_modules/.cache/hoten') },
    filler,
    (line) => process.stderr.write(line + '\n'),
  );
  if (values.json) {
    const scenarios: Record<string, unknown> = {};
    const recordings: Record<string, unknown> = {};
    for (const [name, report] of Object.entries(result.scenarios)) {
      scenarios[name] = report.methods;
      recordings[name] = report.perRecording.map((recording) => ({ file: recording.file, frames: recording.frames }));
    }
    process.stdout.write(JSON.stringify({ database: result.database, scenarios, reliabilityMs: result.reliabilityMs, recordings }) + '\n');
  } else {
    process.stdout.write(formatHeldOutTable(result.scenarios, result.reliabilityMs));
  }
  process.stderr.write(`eval:heldout: done in ${((performance.now() - started) / 1000).toFixed(1)} s\n`);
} catch (error) {
  if (isInputError(error)) fail(error.message);
  throw error;
}
