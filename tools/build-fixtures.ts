/**
 * npm run build:fixtures
 * Regenerates every committed simulated recording under tests/fixtures (FIXTURE_SPECS) by
 * running exactly the `npm run simulate` arguments listed for it, so the README's commands are
 * the truth. Deterministic: the same mocap gives the same bytes. Fails (exit 2) if a BVH is
 * missing or a size budget is exceeded.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { MotionImportError } from '../src/motion/MotionImportError';
import { describeRecording } from '../src/simulation/describeRecording';
import { FIXTURE_BUDGET, FIXTURE_SPECS } from '../src/simulation/fixtureSpecs';
import { parseSimulateArgs } from '../src/simulation/parseSimulateArgs';
import { simulateFromBvh } from '../src/simulation/simulateFromBvh';
import { SimulationError } from '../src/simulation/SimulationError';
import { REPO_ROOT } from './repoPaths';

function fail(message: string): never {
  process.stderr.write(`build-fixtures: ${message}\n`);
  process.exit(2);
}

let total = 0;
for (const fixture of FIXTURE_SPECS) {
  const parsed = parseSimulateArgs(fixture.args);
  if (parsed.kind !== 'run') fail(`${fixture.file}: its arguments ask for --help`);
  const { command } = parsed;
  const bvhPath = resolve(REPO_ROOT, command.bvh);
  let bvhText: string;
  try {
    bvhText = readFileSync(bvhPath, 'utf8');
  } catch (error) {
    fail(`${fixture.file}: cannot read ${bvhPath} (${(error as Error).message}); the CMU clips belong in ../shared/mocap/cmu`);
  }
  const moreTexts: string[] = [];
  for (const more of command.moreBvh ?? []) {
    try {
      moreTexts.push(readFileSync(resolve(REPO_ROOT, more), 'utf8'));
    } catch (error) {
      fail(`${fixture.file}: cannot read ${resolve(REPO_ROOT, more)} (${(error as Error).message}); the CMU clips belong in ../shared/mocap/cmu`);
    }
  }
  let result: ReturnType<typeof simulateFromBvh>;
  try {
    result = simulateFromBvh(command, bvhText, moreTexts);
  } catch (error) {
    if (error instanceof SimulationError || error instanceof MotionImportError) fail(`${fixture.file}: ${error.message}`);
    throw error;
  }
  const out = resolve(REPO_ROOT, command.out);
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, result.text);
  const bytes = Buffer.byteLength(result.text);
  total += bytes;
  process.stdout.write(`${fixture.file}: ${(bytes / 1024).toFixed(0)} KB; ${describeRecording(result.recording).replace(/\n/g, '\n    ')}\n`);
  if (fixture.file.endsWith('/default.skel.jsonl') && bytes > FIXTURE_BUDGET.defaultBytes) fail(`${fixture.file} is ${bytes} bytes, over the ${FIXTURE_BUDGET.defaultBytes}-byte budget; shorten it`);
}
process.stdout.write(`all fixtures: ${(total / 1024).toFixed(0)} KB\n`);
if (total > FIXTURE_BUDGET.totalBytes) fail(`the fixtures are ${total} bytes together, over the ${FIXTURE_BUDGET.totalBytes}-byte budget`);
