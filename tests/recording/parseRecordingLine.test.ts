import { describe, expect, it } from 'vitest';
import { RecordingError, type RecordingErrorCode } from '../../src/recording/RecordingError';
import { parseFrameLine, parseHeaderLine, parseRecordingLine, parseRecordingText } from '../../src/recording/parseRecordingLine';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

const HEADER = { format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: [...SENSOR_JOINTS], source: 'test' };
const JOINT = [10, 1500, 2000, 1, 0, 0, 0, 1, 1];

function frameValue(overrides: Record<string, unknown> = {}): Record<string, unknown> {
  return { t: 33.333, frame: 1, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => JOINT.slice()) }], ...overrides };
}

function withUser(userOverrides: Record<string, unknown>): string {
  const frame = frameValue();
  const users = frame.users as Record<string, unknown>[];
  return JSON.stringify({ ...frame, users: [{ ...users[0], ...userOverrides }] });
}

function withJoint(index: number, joint: unknown): string {
  const joints: unknown[] = Array.from({ length: 15 }, () => JOINT.slice());
  joints[index] = joint;
  return withUser({ joints });
}

function expectError(run: () => unknown, code: RecordingErrorCode, message: string | RegExp): RecordingError {
  try {
    run();
  } catch (error) {
    expect(error).toBeInstanceOf(RecordingError);
    const recordingError = error as RecordingError;
    expect(recordingError.code).toBe(code);
    if (typeof message === 'string') expect(recordingError.message).toBe(message);
    else expect(recordingError.message).toMatch(message);
    return recordingError;
  }
  throw new Error('expected a RecordingError');
}

const AT = { file: 'take.skel.jsonl', line: 812 };

describe('parseHeaderLine', () => {
  it('must accept the header of the spec, written on one line', () => {
    const line =
      '{"format":"skeleton-recording","version":1,"fps":30,"units":"mm","joints":["head","neck","leftShoulder","rightShoulder","leftElbow","rightElbow","leftHand","rightHand","torso","leftHip","rightHip","leftKnee","rightKnee","leftFoot","rightFoot"],"source":"free text (sensor, simulator settings, clip id)"}';
    const header = parseHeaderLine(line, { file: 'take.skel.jsonl', line: 1 });
    expect(header.fps).toBe(30);
    expect(header.joints).toEqual(SENSOR_JOINTS);
    expect(header.source).toBe('free text (sensor, simulator settings, clip id)');
    expect(header.extra).toBeUndefined();
  });

  it('must keep unknown extra keys in extra', () => {
    const header = parseHeaderLine(JSON.stringify({ ...HEADER, clip: '14_05', seed: 3 }));
    expect(header.extra).toEqual({ clip: '14_05', seed: 3 });
  });

  it('must refuse an extra key nested deeper than 32 levels, which the writer could not write back', () => {
    const nested = (depth: number): string => '{"a":'.repeat(depth) + '0' + '}'.repeat(depth);
    const line = (depth: number): string => `${JSON.stringify(HEADER).slice(0, -1)},"settings":${nested(depth)}}`;
    expect(parseHeaderLine(line(32)).extra).toHaveProperty('settings');
    expectError(() => parseHeaderLine(line(33), { file: 'take.skel.jsonl', line: 1 }), 'BAD_HEADER', 'take.skel.jsonl:1: settings: nested deeper than 32 levels; extra header values must be plain JSON a few levels deep');
  });

  it('must refuse a line nested deeper than 64 levels as BAD_JSON before parsing it, quickly', () => {
    const started = performance.now();
    expectError(() => parseRecordingLine('['.repeat(1024 * 1024), { file: 'a.skel.jsonl', line: 3 }), 'BAD_JSON', 'a.skel.jsonl:3: arrays and objects nested deeper than 64 levels; a frame needs 6');
    expectError(() => parseHeaderLine(`${JSON.stringify(HEADER).slice(0, -1)},"x":${'{"a":'.repeat(100_000)}0${'}'.repeat(100_000)}}`), 'BAD_JSON', /nested deeper than 64 levels/);
    expect(performance.now() - started).toBeLessThan(200);
    // Brackets inside strings are text, not nesting.
    expect(parseHeaderLine(JSON.stringify({ ...HEADER, source: '['.repeat(1000) + '\\"{'.repeat(100) })).source).toHaveLength(1300);
  });

  const bad: [string, unknown, string][] = [
    ['format', { ...HEADER, format: 'skeleton' }, 'format: expected "skeleton-recording"'],
    ['missing format', { ...HEADER, format: undefined }, 'format: expected "skeleton-recording"'],
    ['version', { ...HEADER, version: 2 }, 'version: expected 1 (the only version this reader knows)'],
    ['version as string', { ...HEADER, version: '1' }, 'version: expected 1 (the only version this reader knows)'],
    ['fps zero', { ...HEADER, fps: 0 }, 'fps: expected a positive number'],
    ['fps negative', { ...HEADER, fps: -30 }, 'fps: expected a positive number'],
    ['fps string', { ...HEADER, fps: '30' }, 'fps: expected a positive number'],
    ['units', { ...HEADER, units: 'm' }, 'units: expected "mm"'],
    ['joints missing', { ...HEADER, joints: undefined }, 'joints: expected the 15 NiTE2 joint names in NiTE2 order'],
    ['joints short', { ...HEADER, joints: SENSOR_JOINTS.slice(0, 14) }, 'joints: expected the 15 NiTE2 joint names in NiTE2 order'],
    ['joints order', { ...HEADER, joints: ['neck', 'head', ...SENSOR_JOINTS.slice(2)] }, 'joints[0]: expected "head"'],
    ['source type', { ...HEADER, source: 7 }, 'source: expected a string'],
    ['array', [HEADER], 'expected the header object {"format":"skeleton-recording",...}'],
  ];
  for (const [name, value, reason] of bad) {
    it(`must reject a header with bad ${name}, naming the field`, () => {
      expectError(() => parseHeaderLine(JSON.stringify(value), { file: 'take.skel.jsonl', line: 1 }), 'BAD_HEADER', `take.skel.jsonl:1: ${reason}`);
    });
  }

  it('must report BAD_JSON for a line that is not JSON', () => {
    expectError(() => parseHeaderLine('{"format":', { file: 'a.skel.jsonl', line: 1 }), 'BAD_JSON', /^a\.skel\.jsonl:1: not valid JSON \(/);
  });
});

describe('parseFrameLine', () => {
  it('must accept the frame of the spec with numbers for x, y, z', () => {
    const joint = '[120.5,1400,2100,1,0,0,0,1,1]';
    const joints = Array.from({ length: 15 }, () => joint).join(',');
    const line = `{"t":33.333,"frame":1,"users":[{"id":1,"state":"tracked","joints":[${joints}],"truth":{"positions":[${Array.from({ length: 15 }, () => '[1,2,3]').join(',')}],"corrupt":[4,6]}}]}`;
    const frame = parseFrameLine(line, { file: 'take.skel.jsonl', line: 2 });
    expect(frame.t).toBe(33.333);
    expect(frame.users[0].truth?.corrupt).toEqual([4, 6]);
  });

  it('must accept null joints, zero users and all three states', () => {
    expect(parseFrameLine(JSON.stringify(frameValue({ users: [] }))).users).toEqual([]);
    for (const state of ['tracked', 'calibrating', 'lost']) expect(parseFrameLine(withUser({ state })).users[0].state).toBe(state);
    expect(parseFrameLine(withJoint(9, null)).users[0].joints[9]).toBeNull();
  });

  it('must name file, line and field exactly as documented', () => {
    expectError(() => parseFrameLine(withJoint(4, [1, 2, 3]), AT), 'BAD_FIELD', 'take.skel.jsonl:812: users[0].joints[4]: expected 9 numbers or null');
  });

  const bad: [string, string, RecordingErrorCode, string][] = [
    ['t missing', JSON.stringify(frameValue({ t: undefined })), 'BAD_FIELD', 't: expected a finite number of milliseconds >= 0'],
    ['t string', JSON.stringify(frameValue({ t: '0' })), 'BAD_FIELD', 't: expected a finite number of milliseconds >= 0'],
    ['t negative', JSON.stringify(frameValue({ t: -1 })), 'BAD_FIELD', 't: expected a finite number of milliseconds >= 0'],
    ['t infinite (1e999)', '{"t":1e999,"frame":1,"users":[]}', 'BAD_FIELD', 't: expected a finite number of milliseconds >= 0'],
    ['frame fractional', JSON.stringify(frameValue({ frame: 1.5 })), 'BAD_FIELD', 'frame: expected an integer >= 0'],
    ['frame negative', JSON.stringify(frameValue({ frame: -1 })), 'BAD_FIELD', 'frame: expected an integer >= 0'],
    ['users object', JSON.stringify(frameValue({ users: {} })), 'BAD_FIELD', 'users: expected an array of users'],
    ['unknown frame key', JSON.stringify(frameValue({ extra: 1 })), 'BAD_FIELD', 'extra: unknown key'],
    ['header on a frame line', JSON.stringify({ ...frameValue(), format: 'skeleton-recording' }), 'BAD_FIELD', 'format: a header is only allowed on line 1'],
    ['user not object', JSON.stringify(frameValue({ users: [7] })), 'BAD_FIELD', 'users[0]: expected a user object'],
    ['id zero', withUser({ id: 0 }), 'BAD_FIELD', 'users[0].id: expected a positive integer'],
    ['id fractional', withUser({ id: 1.5 }), 'BAD_FIELD', 'users[0].id: expected a positive integer'],
    ['id string', withUser({ id: '1' }), 'BAD_FIELD', 'users[0].id: expected a positive integer'],
    ['state', withUser({ state: 'TRACKED' }), 'BAD_FIELD', 'users[0].state: expected "tracked", "calibrating" or "lost"'],
    ['unknown user key', withUser({ pose: 'psi' }), 'BAD_FIELD', 'users[0].pose: unknown key'],
    ['14 joints', withUser({ joints: Array.from({ length: 14 }, () => null) }), 'BAD_FIELD', 'users[0].joints: expected an array of 15 entries'],
    ['16 joints', withUser({ joints: Array.from({ length: 16 }, () => null) }), 'BAD_FIELD', 'users[0].joints: expected an array of 15 entries'],
    ['8 numbers', withJoint(4, JOINT.slice(0, 8)), 'BAD_FIELD', 'users[0].joints[4]: expected 9 numbers or null'],
    ['10 numbers', withJoint(4, [...JOINT, 1]), 'BAD_FIELD', 'users[0].joints[4]: expected 9 numbers or null'],
    ['a string in a joint', withJoint(4, [...JOINT.slice(0, 8), '1']), 'BAD_FIELD', 'users[0].joints[4]: expected 9 numbers or null'],
    ['a null in a joint', withJoint(14, [null, ...JOINT.slice(1)]), 'BAD_FIELD', 'users[0].joints[14]: expected 9 numbers or null'],
    ['joint as object', withJoint(0, { x: 1 }), 'BAD_FIELD', 'users[0].joints[0]: expected 9 numbers or null'],
    ['pc above 1', withJoint(2, [0, 0, 0, 1.5, 0, 0, 0, 1, 1]), 'BAD_FIELD', 'users[0].joints[2]: position confidence (entry 3) must be in [0, 1]'],
    ['pc negative', withJoint(2, [0, 0, 0, -0.1, 0, 0, 0, 1, 1]), 'BAD_FIELD', 'users[0].joints[2]: position confidence (entry 3) must be in [0, 1]'],
    ['qc above 1', withJoint(3, [0, 0, 0, 1, 0, 0, 0, 1, 2]), 'BAD_FIELD', 'users[0].joints[3]: orientation confidence (entry 8) must be in [0, 1]'],
    ['truth not object', withUser({ truth: [] }), 'BAD_FIELD', 'users[0].truth: expected an object {"positions":[...],"corrupt":[...]}'],
    ['truth 14 positions', withUser({ truth: { positions: Array.from({ length: 14 }, () => [0, 0, 0]), corrupt: [] } }), 'BAD_FIELD', 'users[0].truth.positions: expected an array of 15 positions'],
    ['truth position of 2', withUser({ truth: { positions: Array.from({ length: 15 }, (_, i) => (i === 7 ? [0, 0] : [0, 0, 0])), corrupt: [] } }), 'BAD_FIELD', 'users[0].truth.positions[7]: expected 3 numbers'],
    ['truth corrupt missing', withUser({ truth: { positions: Array.from({ length: 15 }, () => [0, 0, 0]) } }), 'BAD_FIELD', 'users[0].truth.corrupt: expected an array of joint indices'],
    ['truth corrupt 15', withUser({ truth: { positions: Array.from({ length: 15 }, () => [0, 0, 0]), corrupt: [15] } }), 'BAD_FIELD', 'users[0].truth.corrupt[0]: expected a joint index 0..14'],
    ['truth corrupt fractional', withUser({ truth: { positions: Array.from({ length: 15 }, () => [0, 0, 0]), corrupt: [1.5] } }), 'BAD_FIELD', 'users[0].truth.corrupt[0]: expected a joint index 0..14'],
    ['truth corrupt duplicate', withUser({ truth: { positions: Array.from({ length: 15 }, () => [0, 0, 0]), corrupt: [4, 6, 4] } }), 'BAD_FIELD', 'users[0].truth.corrupt[2]: duplicate joint index 4'],
    ['truth unknown key', withUser({ truth: { positions: Array.from({ length: 15 }, () => [0, 0, 0]), corrupt: [], pose: 1 } }), 'BAD_FIELD', 'users[0].truth.pose: unknown key'],
    ['empty line', '', 'BAD_JSON', 'empty line; every line must be one JSON object'],
    ['truncated JSON', withUser({}).slice(0, 40), 'BAD_JSON', ''],
  ];
  for (const [name, line, code, reason] of bad) {
    it(`must reject ${name} with ${code}, naming file:line:field`, () => {
      if (reason === '') {
        expectError(() => parseFrameLine(line, AT), code, /^take\.skel\.jsonl:812: not valid JSON \(/);
        return;
      }
      const error = expectError(() => parseFrameLine(line, AT), code, `take.skel.jsonl:812: ${reason}`);
      expect(error.file).toBe('take.skel.jsonl');
      expect(error.line).toBe(812);
    });
  }

  it('must reject duplicate user ids in one frame', () => {
    const frame = frameValue();
    const user = (frame.users as unknown[])[0];
    expectError(() => parseFrameLine(JSON.stringify({ ...frame, users: [user, user] }), AT), 'BAD_FIELD', 'take.skel.jsonl:812: users[1].id: duplicate user id 1');
  });

  it('must report NOT_MONOTONIC when t goes back, and accept an equal t', () => {
    expect(parseFrameLine(JSON.stringify(frameValue({ t: 33.333 })), { previousT: 33.333 }).t).toBe(33.333);
    expectError(() => parseFrameLine(JSON.stringify(frameValue({ t: 20 })), { ...AT, previousT: 33.333 }), 'NOT_MONOTONIC', "take.skel.jsonl:812: t: 20 is smaller than the previous frame's t (33.333)");
  });

  it('must not let a __proto__ key through', () => {
    expectError(() => parseFrameLine('{"t":0,"frame":0,"users":[],"__proto__":{"x":1}}', AT), 'BAD_FIELD', 'take.skel.jsonl:812: __proto__: unknown key');
  });
});

describe('parseRecordingLine', () => {
  it('must tell a header from a frame', () => {
    expect(parseRecordingLine(JSON.stringify(HEADER)).kind).toBe('header');
    expect(parseRecordingLine(JSON.stringify(frameValue())).kind).toBe('frame');
  });
});

describe('parseRecordingText', () => {
  it('must read a whole text and name the line of the first bad frame', () => {
    const good = [JSON.stringify(HEADER), JSON.stringify(frameValue({ t: 0, frame: 0 })), JSON.stringify(frameValue({ t: 33.3, frame: 1 }))];
    expect(parseRecordingText(good.join('\n') + '\n').frames).toHaveLength(2);
    const bad = [...good, JSON.stringify(frameValue({ t: 10, frame: 2 }))].join('\n');
    expectError(() => parseRecordingText(bad, 'x.skel.jsonl'), 'NOT_MONOTONIC', "x.skel.jsonl:4: t: 10 is smaller than the previous frame's t (33.3)");
  });

  it('must report EMPTY for an empty text', () => {
    expectError(() => parseRecordingText('', 'x.skel.jsonl'), 'EMPTY', 'x.skel.jsonl:1: no header line; line 1 must be the header');
  });
});
