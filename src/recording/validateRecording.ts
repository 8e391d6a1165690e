import { SENSOR_JOINTS, SENSOR_JOINT_COUNT } from '../skeleton/sensorJoints';
import { RecordingError, type RecordingLocation } from './RecordingError';
import type { RecordedFrame, RecordedJoint, RecordedTruth, RecordedUser, RecordingHeader, UserState } from './recordingTypes';

/**
 * Validation of skeleton-recording v1 values that are already parsed from JSON. Every field is
 * checked; the result is a fresh object holding only the fields the spec defines, so a caller
 * can never pass on a key it did not validate. Failures throw RecordingError naming the field.
 *
 * Pure: no Node imports, shared by the file reader, the bridge and the browser client.
 */

const HEADER_KEYS = new Set(['format', 'version', 'fps', 'units', 'joints', 'source']);
const FRAME_KEYS = new Set(['t', 'frame', 'users']);
const USER_KEYS = new Set(['id', 'state', 'joints', 'truth']);
const TRUTH_KEYS = new Set(['positions', 'corrupt']);
const USER_STATES: ReadonlySet<string> = new Set<UserState>(['tracked', 'calibrating', 'lost']);
/** Values per recorded joint: x, y, z (mm), pc, qx, qy, qz, qw, qc. */
const JOINT_STRIDE = 9;
const PC_INDEX = 3;
const QC_INDEX = 8;
/**
 * Deepest nesting of arrays and objects kept in an extra header key. The header is written
 * back with JSON.stringify (the recorder), which recurses once per level and overflows the
 * stack some thousands of levels down; no header needs more than a few.
 */
export const MAX_EXTRA_DEPTH = 32;

export interface FrameValidationOptions {
  /** `t` of the previous frame of the same stream; a smaller `t` is NOT_MONOTONIC. */
  previousT?: number;
  /** Prepended to every field path, e.g. 'frame.' for a frame inside a wire message. */
  fieldPrefix?: string;
}

function isPlainObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

function isFiniteNumber(value: unknown): value is number {
  return typeof value === 'number' && Number.isFinite(value);
}

/** Validates line 1 of a recording. Unknown extra keys are kept in `extra`. */
export function validateHeader(value: unknown, location: RecordingLocation): RecordingHeader {
  const fail = (field: string, reason: string): never => {
    throw new RecordingError('BAD_HEADER', location, field, reason);
  };
  if (!isPlainObject(value)) return fail('', 'expected the header object {"format":"skeleton-recording",...}');
  if (value.format !== 'skeleton-recording') fail('format', 'expected "skeleton-recording"');
  if (value.version !== 1) fail('version', 'expected 1 (the only version this reader knows)');
  if (!isFiniteNumber(value.fps) || value.fps <= 0) fail('fps', 'expected a positive number');
  if (value.units !== 'mm') fail('units', 'expected "mm"');
  const joints = value.joints;
  if (!Array.isArray(joints) || joints.length !== SENSOR_JOINT_COUNT) {
    fail('joints', `expected the ${SENSOR_JOINT_COUNT} NiTE2 joint names in NiTE2 order`);
  } else {
    for (let i = 0; i < SENSOR_JOINT_COUNT; i++) {
      if (joints[i] !== SENSOR_JOINTS[i]) fail(`joints[${i}]`, `expected "${SENSOR_JOINTS[i]}"`);
    }
  }
  // `source` is free text; the spec shows it in every header but does not forbid leaving it out.
  if (value.source !== undefined && typeof value.source !== 'string') fail('source', 'expected a string');
  const header: RecordingHeader = {
    format: 'skeleton-recording',
    version: 1,
    fps: value.fps as number,
    units: 'mm',
    joints: SENSOR_JOINTS,
    source: typeof value.source === 'string' ? value.source : '',
  };
  const extraKeys = Object.keys(value).filter((key) => !HEADER_KEYS.has(key));
  for (const key of extraKeys) {
    if (nestedDeeperThan(value[key], MAX_EXTRA_DEPTH)) fail(key, `nested deeper than ${MAX_EXTRA_DEPTH} levels; extra header values must be plain JSON a few levels deep`);
  }
  if (extraKeys.length > 0) header.extra = Object.fromEntries(extraKeys.map((key) => [key, value[key]]));
  return header;
}

/** Whether arrays and objects in `value` nest more than `limit` levels (iterative: the value may be deeper than the stack). */
function nestedDeeperThan(value: unknown, limit: number): boolean {
  const stack: Array<{ value: unknown; depth: number }> = [{ value, depth: 0 }];
  while (stack.length > 0) {
    const { value: current, depth } = stack.pop()!;
    if (typeof current !== 'object' || current === null) continue;
    if (depth + 1 > limit) return true;
    for (const child of Object.values(current)) stack.push({ value: child, depth: depth + 1 });
  }
  return false;
}

/** Validates one frame line's value. Throws BAD_FIELD or NOT_MONOTONIC. */
export function validateFrame(value: unknown, location: RecordingLocation, options: FrameValidationOptions = {}): RecordedFrame {
  const prefix = options.fieldPrefix ?? '';
  // The frame as a whole is named by the prefix without its dot ('frame'), or by nothing.
  const fieldName = (field: string): string => (field === '' ? prefix.replace(/\.$/, '') : prefix + field);
  const fail = (field: string, reason: string): never => {
    throw new RecordingError('BAD_FIELD', location, fieldName(field), reason);
  };
  if (!isPlainObject(value)) return fail('', 'expected a frame object {"t":...,"frame":...,"users":[...]}');
  if ('format' in value) fail('format', 'a header is only allowed on line 1');
  rejectUnknownKeys(value, FRAME_KEYS, '', fail);
  const t = value.t;
  if (!isFiniteNumber(t) || t < 0) return fail('t', 'expected a finite number of milliseconds >= 0');
  if (options.previousT !== undefined && t < options.previousT) {
    throw new RecordingError('NOT_MONOTONIC', location, fieldName('t'), `${t} is smaller than the previous frame's t (${options.previousT})`);
  }
  const frame = value.frame;
  if (!Number.isSafeInteger(frame) || (frame as number) < 0) fail('frame', 'expected an integer >= 0');
  if (!Array.isArray(value.users)) return fail('users', 'expected an array of users');
  const users: RecordedUser[] = [];
  const ids = new Set<number>();
  for (let u = 0; u < value.users.length; u++) {
    const user = validateUser(value.users[u], `users[${u}]`, fail);
    if (ids.has(user.id)) fail(`users[${u}].id`, `duplicate user id ${user.id}`);
    ids.add(user.id);
    users.push(user);
  }
  return { t, frame: frame as number, users };
}

type Fail = (field: string, reason: string) => never;

function rejectUnknownKeys(value: Record<string, unknown>, known: ReadonlySet<string>, path: string, fail: Fail): void {
  for (const key in value) {
    if (!Object.prototype.hasOwnProperty.call(value, key)) continue;
    if (!known.has(key)) fail(path === '' ? key : `${path}.${key}`, 'unknown key');
  }
}

function validateUser(value: unknown, path: string, fail: Fail): RecordedUser {
  if (!isPlainObject(value)) return fail(path, 'expected a user object');
  rejectUnknownKeys(value, USER_KEYS, path, fail);
  const id = value.id;
  if (!Number.isSafeInteger(id) || (id as number) < 1) fail(`${path}.id`, 'expected a positive integer');
  if (typeof value.state !== 'string' || !USER_STATES.has(value.state)) {
    fail(`${path}.state`, 'expected "tracked", "calibrating" or "lost"');
  }
  const joints = value.joints;
  if (!Array.isArray(joints) || joints.length !== SENSOR_JOINT_COUNT) {
    return fail(`${path}.joints`, `expected an array of ${SENSOR_JOINT_COUNT} entries`);
  }
  const outJoints: RecordedJoint[] = new Array(SENSOR_JOINT_COUNT);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) outJoints[j] = validateJoint(joints[j], `${path}.joints[${j}]`, fail);
  const user: RecordedUser = { id: id as number, state: value.state as UserState, joints: outJoints };
  if (value.truth !== undefined) user.truth = validateTruth(value.truth, `${path}.truth`, fail);
  return user;
}

function validateJoint(value: unknown, path: string, fail: Fail): RecordedJoint {
  if (value === null) return null;
  if (!Array.isArray(value) || value.length !== JOINT_STRIDE) return fail(path, 'expected 9 numbers or null');
  for (let k = 0; k < JOINT_STRIDE; k++) {
    if (!isFiniteNumber(value[k])) fail(path, 'expected 9 numbers or null');
  }
  const pc = value[PC_INDEX] as number;
  const qc = value[QC_INDEX] as number;
  if (pc < 0 || pc > 1) fail(path, 'position confidence (entry 3) must be in [0, 1]');
  if (qc < 0 || qc > 1) fail(path, 'orientation confidence (entry 8) must be in [0, 1]');
  return value.slice() as RecordedJoint;
}

function validateTruth(value: unknown, path: string, fail: Fail): RecordedTruth {
  if (!isPlainObject(value)) return fail(path, 'expected an object {"positions":[...],"corrupt":[...]}');
  rejectUnknownKeys(value, TRUTH_KEYS, path, fail);
  const positions = value.positions;
  if (!Array.isArray(positions) || positions.length !== SENSOR_JOINT_COUNT) {
    return fail(`${path}.positions`, `expected an array of ${SENSOR_JOINT_COUNT} positions`);
  }
  const outPositions: [number, number, number][] = new Array(SENSOR_JOINT_COUNT);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const p = positions[j];
    if (!Array.isArray(p) || p.length !== 3 || !isFiniteNumber(p[0]) || !isFiniteNumber(p[1]) || !isFiniteNumber(p[2])) {
      fail(`${path}.positions[${j}]`, 'expected 3 numbers');
    }
    outPositions[j] = [p[0], p[1], p[2]];
  }
  const corrupt = value.corrupt;
  if (!Array.isArray(corrupt)) return fail(`${path}.corrupt`, 'expected an array of joint indices');
  if (corrupt.length > SENSOR_JOINT_COUNT) fail(`${path}.corrupt`, `expected at most ${SENSOR_JOINT_COUNT} distinct joint indices`);
  const seen = new Set<number>();
  for (let k = 0; k < corrupt.length; k++) {
    const index = corrupt[k];
    if (!Number.isInteger(index) || index < 0 || index >= SENSOR_JOINT_COUNT) {
      fail(`${path}.corrupt[${k}]`, `expected a joint index 0..${SENSOR_JOINT_COUNT - 1}`);
    }
    if (seen.has(index)) fail(`${path}.corrupt[${k}]`, `duplicate joint index ${index}`);
    seen.add(index);
  }
  return { positions: outPositions, corrupt: corrupt.slice() as number[] };
}
