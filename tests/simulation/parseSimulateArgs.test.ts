import { describe, expect, it } from 'vitest';
import { parseSimulateArgs, SIMULATE_USAGE } from '../../src/simulation/parseSimulateArgs';
import { SENSOR_PROFILE_NAMES } from '../../src/simulation/sensorProfiles';
import { SimulationError } from '../../src/simulation/SimulationError';

const base = ['--bvh', '../shared/mocap/cmu/29_03.bvh', '--scenario', 'mixed', '--seed', '7', '--out', 'take.skel.jsonl'];

function codeOf(args: string[]): string {
  try {
    parseSimulateArgs(args);
  } catch (error) {
    expect(error).toBeInstanceOf(SimulationError);
    expect((error as Error).message).not.toContain('\n');
    return (error as SimulationError).code;
  }
  return 'none';
}

describe('parseSimulateArgs', () => {
  it('must parse a full command into simulation options', () => {
    const parsed = parseSimulateArgs([...base, '--start', '2.5', '--duration=5', '--distance', '3', '--rate', '0.5', '--no-truth', '--fps-override', '60']);
    expect(parsed).toEqual({
      kind: 'run',
      command: {
        bvh: '../shared/mocap/cmu/29_03.bvh',
        out: 'take.skel.jsonl',
        sourceFps: 60,
        options: { scenario: 'mixed', seed: 7, startSeconds: 2.5, durationSeconds: 5, distanceMetres: 3, rate: 0.5, includeTruth: false, clipName: '29_03' },
      },
    });
  });

  it('must take a sensor profile, and leave it out for the default so NiTE2 commands parse as before', () => {
    const parsed = parseSimulateArgs([...base, '--profile', 'kinect1']);
    expect(parsed.kind === 'run' && parsed.command.options.profile).toBe('kinect1');
    const plain = parseSimulateArgs(base);
    expect(plain.kind === 'run' && 'profile' in plain.command.options).toBe(false);
    expect(codeOf([...base, '--profile', 'kinect3'])).toBe('UNKNOWN_PROFILE');
    expect(codeOf([...base, '--profile'])).toBe('BAD_OPTION');
    expect(SIMULATE_USAGE).toContain('--profile NAME');
    for (const name of SENSOR_PROFILE_NAMES) expect(SIMULATE_USAGE).toContain(`  ${name}`);
  });

  it('must take several people, a repeated --bvh and --cross, and leave them out for one person', () => {
    const parsed = parseSimulateArgs([...base, '--people', '3', '--bvh', 'clips/14_25.bvh', '--cross']);
    expect(parsed.kind === 'run' && parsed.command).toEqual({
      bvh: '../shared/mocap/cmu/29_03.bvh',
      moreBvh: ['clips/14_25.bvh'],
      out: 'take.skel.jsonl',
      sourceFps: undefined,
      options: { scenario: 'mixed', seed: 7, startSeconds: undefined, durationSeconds: undefined, distanceMetres: undefined, rate: undefined, includeTruth: true, clipName: '29_03', people: 3, cross: true },
    });
    for (const args of [base, [...base, '--people', '1']]) {
      const plain = parseSimulateArgs(args);
      if (plain.kind !== 'run') throw new Error('expected a run command');
      expect('moreBvh' in plain.command || 'people' in plain.command.options || 'cross' in plain.command.options).toBe(false);
    }
    expect(codeOf([...base, '--people', '0'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--people', '7'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--people', 'two'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--people', '2', '--people', '3'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--bvh', 'b.bvh'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--people', '2', '--bvh', 'b.bvh', '--bvh', 'c.bvh'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--cross'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--people', '2', '--cross=yes'])).toBe('BAD_OPTION');
    expect(SIMULATE_USAGE).toContain('--people N');
    expect(SIMULATE_USAGE).toContain('--cross');
  });

  it('must ask for the usage text with --help', () => {
    expect(parseSimulateArgs(['--help'])).toEqual({ kind: 'help' });
  });

  it('must reject bad input with stable codes and one-line messages', () => {
    expect(codeOf(['--scenario', 'mixed', '--seed', '7', '--out', 'x'])).toBe('BAD_OPTION');
    expect(codeOf(base.map((arg) => (arg === 'mixed' ? 'sideways' : arg)))).toBe('UNKNOWN_SCENARIO');
    expect(codeOf(base.map((arg) => (arg === '7' ? 'seven' : arg)))).toBe('BAD_SEED');
    expect(codeOf(base.map((arg) => (arg === '7' ? '-1' : arg)))).toBe('BAD_SEED');
    expect(codeOf(base.map((arg) => (arg === '7' ? '4294967296' : arg)))).toBe('BAD_SEED');
    expect(codeOf([...base, '--distance', 'far'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--fps-override', '0'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--colour', 'red'])).toBe('BAD_OPTION');
    expect(codeOf([...base, '--seed', '8'])).toBe('BAD_OPTION');
    expect(codeOf([...base, 'stray'])).toBe('BAD_OPTION');
  });
});
