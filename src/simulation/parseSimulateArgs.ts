import { MAX_SEED } from '../math/rng';
import { isScenarioName, SCENARIO_DESCRIPTIONS, SCENARIO_NAMES } from './scenarios';
import { DEFAULT_SENSOR_PROFILE, isSensorProfileName, SENSOR_PROFILE_NAMES, SENSOR_PROFILES } from './sensorProfiles';
import { REUSE_OFFSET_SECONDS } from './clipWindows';
import { GROUP_LAYOUT, MAX_PEOPLE } from './groupLayout';
import type { SimulationOptions } from './simulateRecording';
import { SimulationError } from './SimulationError';

/**
 * The `npm run simulate` command line, parsed without Node so that build-fixtures runs exactly
 * the same commands as the README shows. Throws SimulationError (BAD_OPTION, BAD_SEED,
 * UNKNOWN_SCENARIO, UNKNOWN_PROFILE) with a message that says what to do.
 */
export interface SimulateCommand {
  /** Path of the (first) BVH file, as given. */
  readonly bvh: string;
  /** Paths of the further BVH files (--bvh given again), in order: people 2, 3, … take them; left out when there are none. */
  readonly moreBvh?: readonly string[];
  /** Path of the output .skel.jsonl, as given. */
  readonly out: string;
  /** Frame rate of the BVH file when its header is wrong (importBvh's sourceFps). */
  readonly sourceFps?: number;
  /** Everything simulateRecording needs except the clips (clipName is the first file's base name). */
  readonly options: SimulationOptions;
}

const [minSpacing, maxSpacing] = GROUP_LAYOUT.spacingMetres;
const [minRow, maxRow] = GROUP_LAYOUT.rowDepthMetres;

export const SIMULATE_USAGE = [
  'usage: npm run simulate -- --bvh CLIP.bvh [--bvh MORE.bvh ...] --scenario NAME --seed N --out FILE.skel.jsonl',
  '         [--people N] [--cross] [--profile NAME] [--start SECONDS] [--duration SECONDS] [--distance METRES] [--rate FACTOR] [--no-truth] [--fps-override FPS]',
  `several people (--people 1..${MAX_PEOPLE}, default 1): side by side ${minSpacing}–${maxSpacing} m apart, neighbours ${minRow}–${maxRow} m nearer or farther;`,
  `  person N takes the Nth --bvh clip (with fewer clips, each reuse starts ${REUSE_OFFSET_SECONDS} s later); a nearer body hides joints of`,
  '  the people behind it (lost or inferred, listed in their truth); ids swap when two people cross; --cross: persons 1 and 2 exchange places',
  'scenarios:',
  ...SCENARIO_NAMES.map((name) => `  ${name.padEnd(15)} ${SCENARIO_DESCRIPTIONS[name]}`),
  `sensor profiles (docs/sensor-profiles.md; default ${DEFAULT_SENSOR_PROFILE}):`,
  ...SENSOR_PROFILE_NAMES.map((name) => `  ${name.padEnd(15)} ${SENSOR_PROFILES[name].tracker}`),
].join('\n');

const VALUE_FLAGS = new Set(['bvh', 'scenario', 'profile', 'seed', 'out', 'start', 'duration', 'distance', 'rate', 'fps-override', 'people']);
/** Value flags that may be given more than once (their values in order). */
const REPEATABLE_FLAGS = new Set(['bvh']);
const BOOLEAN_FLAGS = new Set(['no-truth', 'cross', 'help']);

/** Result of parsing: a command to run, or a request for the usage text. */
export type ParsedSimulateArgs = { kind: 'help' } | { kind: 'run'; command: SimulateCommand };

/** Parses `--flag value`, `--flag=value` and boolean flags; every flag at most once, except --bvh. */
export function parseSimulateArgs(args: readonly string[]): ParsedSimulateArgs {
  const values = new Map<string, string>();
  const bvhFiles: string[] = [];
  const flags = new Set<string>();
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    const match = /^--([a-z-]+)(?:=(.*))?$/.exec(arg);
    if (match === null) throw new SimulationError('BAD_OPTION', `unexpected argument "${arg}"; options start with --, see --help`);
    const [, name, inline] = match;
    if (BOOLEAN_FLAGS.has(name)) {
      if (inline !== undefined) throw new SimulationError('BAD_OPTION', `--${name} takes no value`);
      flags.add(name);
      continue;
    }
    if (!VALUE_FLAGS.has(name)) throw new SimulationError('BAD_OPTION', `unknown option --${name}; see --help`);
    if (values.has(name) && !REPEATABLE_FLAGS.has(name)) throw new SimulationError('BAD_OPTION', `--${name} is given twice; give it once`);
    const value = inline ?? args[++i];
    if (value === undefined || (inline === undefined && value.startsWith('--'))) throw new SimulationError('BAD_OPTION', `--${name} needs a value`);
    if (name === 'bvh') bvhFiles.push(value);
    if (!values.has(name)) values.set(name, value);
  }
  if (flags.has('help')) return { kind: 'help' };

  const required = (name: string, example: string): string => {
    const value = values.get(name);
    if (value === undefined || value === '') throw new SimulationError('BAD_OPTION', `--${name} is missing; give e.g. --${name} ${example}`);
    return value;
  };
  const bvh = required('bvh', '../shared/mocap/cmu/29_03.bvh');
  const moreBvh = bvhFiles.slice(1);
  if (moreBvh.includes('')) throw new SimulationError('BAD_OPTION', '--bvh needs a file, e.g. --bvh ../shared/mocap/cmu/29_03.bvh');
  const scenario = required('scenario', 'mixed');
  if (!isScenarioName(scenario)) throw new SimulationError('UNKNOWN_SCENARIO', `--scenario ${scenario}: unknown scenario; use one of ${SCENARIO_NAMES.join(', ')}`);
  const profile = values.get('profile');
  if (profile !== undefined && !isSensorProfileName(profile)) throw new SimulationError('UNKNOWN_PROFILE', `--profile ${profile}: unknown sensor profile; use one of ${SENSOR_PROFILE_NAMES.join(', ')}`);
  const seedText = required('seed', '7');
  if (!/^\d+$/.test(seedText) || Number(seedText) > MAX_SEED) throw new SimulationError('BAD_SEED', `--seed ${seedText}: expected a whole number from 0 to ${MAX_SEED}, e.g. --seed 7`);
  const out = required('out', 'take.skel.jsonl');

  const number = (name: string, what: string): number | undefined => {
    const text = values.get(name);
    if (text === undefined) return undefined;
    const value = Number(text);
    if (text.trim() === '' || !Number.isFinite(value)) throw new SimulationError('BAD_OPTION', `--${name} ${text}: expected ${what}`);
    return value;
  };
  const sourceFps = number('fps-override', 'the BVH frame rate in frames per second, e.g. 120');
  if (sourceFps !== undefined && !(sourceFps > 0 && sourceFps <= 1000)) throw new SimulationError('BAD_OPTION', `--fps-override ${sourceFps}: expected a frame rate from 1 to 1000`);
  const people = peopleOf(values.get('people'), bvhFiles.length);
  const cross = flags.has('cross');
  if (cross && people < 2) throw new SimulationError('BAD_OPTION', '--cross needs at least two people; give --people 2 or more');
  const options: SimulationOptions = {
    scenario,
    // Left out for the default, so that a NiTE2 command parses exactly as it did before profiles existed.
    ...(profile === undefined ? {} : { profile }),
    seed: Number(seedText),
    startSeconds: number('start', 'a time in seconds, e.g. 2.5'),
    durationSeconds: number('duration', 'a length in seconds, e.g. 5'),
    distanceMetres: number('distance', 'a distance in metres, e.g. 2.5'),
    rate: number('rate', 'a factor, e.g. 0.5 for half as many failures'),
    includeTruth: !flags.has('no-truth'),
    clipName: bvhClipName(bvh),
    // Left out for one person, so that a one-person command parses exactly as it did before groups existed.
    ...(people === 1 ? {} : { people }),
    ...(cross ? { cross } : {}),
  };
  return { kind: 'run', command: { bvh, ...(moreBvh.length === 0 ? {} : { moreBvh }), out, sourceFps, options } };
}

/** A clip's name from its file's path: the base name without `.bvh`. */
export function bvhClipName(path: string): string {
  return path.replace(/\\/g, '/').split('/').pop()!.replace(/\.bvh$/i, '');
}

/** --people (default 1), checked against the number of --bvh clips. */
function peopleOf(text: string | undefined, clips: number): number {
  if (text === undefined) {
    if (clips > 1) throw new SimulationError('BAD_OPTION', `--bvh is given ${clips} times for one person; give --people ${clips}, or one --bvh`);
    return 1;
  }
  const people = Number(text);
  if (!/^\d+$/.test(text) || people < 1 || people > MAX_PEOPLE) throw new SimulationError('BAD_OPTION', `--people ${text}: expected a number of people from 1 to ${MAX_PEOPLE}, e.g. --people 2`);
  if (clips > people) throw new SimulationError('BAD_OPTION', `--bvh is given ${clips} times for ${people} ${people === 1 ? 'person' : 'people'}; give --people ${clips}, or fewer --bvh`);
  return people;
}
