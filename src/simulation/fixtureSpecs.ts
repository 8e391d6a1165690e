/**
 * The committed simulated recordings under tests/fixtures, each with the exact `npm run
 * simulate` arguments that make it (paths relative to the repository root, BVH files from
 * ../shared/mocap/cmu). tools/build-fixtures.ts runs these; tests/fixtures/README.md lists
 * them; a test checks that the two agree.
 *
 * The eval-* fixtures use only clips held out of the evaluation database: 29_03, 14_25,
 * 14_31 and 16_15.
 */
export interface FixtureSpec {
  /** Output path relative to the repository root (also the --out argument). */
  readonly file: string;
  /** What the fixture is for. */
  readonly purpose: string;
  /** Arguments after `npm run simulate --`. */
  readonly args: readonly string[];
}

const CMU = '../shared/mocap/cmu';

function spec(name: string, purpose: string, clip: string, scenario: string, seed: number, extra: readonly string[]): FixtureSpec {
  const file = `tests/fixtures/${name}.skel.jsonl`;
  return { file, purpose, args: ['--bvh', `${CMU}/${clip}.bvh`, '--scenario', scenario, '--seed', String(seed), ...extra, '--out', file] };
}

/** Clips the evaluation database is built without; eval-* fixtures come only from these. */
export const HELD_OUT_CLIPS: readonly string[] = Object.freeze(['29_03', '14_25', '14_31', '16_15']);

export const FIXTURE_SPECS: readonly FixtureSpec[] = Object.freeze([
  spec('default', 'what `npm start` replays by default: 20 s of directing traffic, mild mixed failures, no truth', '14_24', 'mixed', 27, ['--start', '5', '--duration', '20', '--rate', '0.6', '--no-truth']),
  spec('eval-clean', 'noise only, with truth', '29_03', 'clean', 1, ['--start', '8', '--duration', '5']),
  spec('eval-mixed', 'all failures interleaved, with truth', '14_25', 'mixed', 57, ['--start', '0', '--duration', '6', '--rate', '3']),
  spec('eval-occlusion', 'one limb occluded (lost and inferred episodes), with truth', '29_03', 'occlusion', 6, ['--start', '6', '--duration', '6']),
  spec('eval-interference', 'an arm merged into the hip/torso at full confidence, with truth', '14_25', 'interference', 4, ['--start', '14', '--duration', '5']),
  spec('eval-backwards-legs', 'knees bent the wrong way on a stepstool, with truth', '14_31', 'backwards-legs', 5, ['--start', '2', '--duration', '5']),
  spec('eval-jumps', 'joints jumping 20–40 cm for 2–6 frames, with truth', '29_03', 'jumps', 6, ['--start', '0', '--duration', '5']),
  spec('eval-swap', 'left/right limbs swapped while walking, with truth', '16_15', 'swap', 7, ['--start', '1', '--duration', '2.9', '--distance', '3']),
  spec('eval-privacy', 'privacy mode (7 joints null), with truth of all 15', '29_03', 'privacy', 8, ['--start', '12', '--duration', '5']),
  spec('occluded-arm', 'an arm lost (pc 0) for seconds at a time, for the browser overlay test; no truth', '14_24', 'long-occlusion', 9, ['--start', '5', '--duration', '8', '--no-truth']),
  spec('privacy-standing', 'a standing person in privacy mode, as the wire delivers it; no truth', '14_04', 'privacy', 10, ['--start', '0', '--duration', '6', '--no-truth']),
  spec('two-people', 'two people side by side at different depths (directing traffic, each their own clip), for the several-people browser test; no truth', '14_24', 'clean', 31, ['--bvh', `${CMU}/14_25.bvh`, '--people', '2', '--start', '4', '--duration', '8', '--no-truth']),
]);

/** The command line for a fixture as a user types it (README). */
export function fixtureCommand(fixture: FixtureSpec): string {
  return `npm run simulate -- ${fixture.args.join(' ')}`;
}

/** Size budgets, bytes: the default replay and all fixtures together. */
export const FIXTURE_BUDGET = Object.freeze({ defaultBytes: 700 * 1024, totalBytes: 4 * 1024 * 1024 });
