import { closeSync, openSync, readFileSync, writeSync } from 'node:fs';
import { resolve } from 'node:path';
import { PassThrough } from 'node:stream';
import { isDeepStrictEqual } from 'node:util';
import { afterAll, describe, expect, it } from 'vitest';
import { formatFrameLine, formatHeaderLine, toWrittenFrame } from '../../src/recording/formatRecording';
import { MAX_RECORDING_LINE_BYTES, parseFrameLine, parseHeaderLine, parseRecordingLine, type ParsedLine } from '../../src/recording/parseRecordingLine';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import { RecordingError, type RecordingErrorCode } from '../../src/recording/RecordingError';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { validateFrame } from '../../src/recording/validateRecording';
import type { Rng } from '../../src/math/rng';
import { SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { createReplaySource } from '../../server/sources/ReplaySource';
import { SourceError, type SourceErrorCode } from '../../server/sources/SkeletonSource';
import { createStdinSource } from '../../server/sources/StdinSource';
import { createTempDir } from '../recording/testFiles';
import { caseIndices, caseLabel, caseRng, describeFindings, elapsed, type FuzzFinding, MIB, mutateJson, mutateJsonText, nestedArrays, nestedObjects, notCodedError, NUMBER_TEXTS, ODD_VALUES, ONLY_CASE, memoryGrowth, settledMemory, startTiming } from './fuzzKit';

/**
 * Fuzzes the recording readers with lines and files made from the fixtures: structural and
 * textual mutations, numbers JSON cannot hold (1e400, NaN), deep nesting, very long lines,
 * 10,000 users in a frame, keys that shadow Object.prototype. The line parser must return a
 * header or frame that writes back and reads again as the same, or throw RecordingError with a
 * documented code naming the line; the file reader, the replay source and the stdin source
 * must do the same for whole files and streams, with memory bounded whatever the line length.
 */

const LINE_CASES = 12_000;
const STREAM_CASES = 600;

const RECORDING_CODES: Readonly<Record<RecordingErrorCode, true>> = {
  EMPTY: true,
  BAD_JSON: true,
  BAD_HEADER: true,
  BAD_FIELD: true,
  NOT_MONOTONIC: true,
  NOT_FOUND: true,
  READ_FAILED: true,
  LINE_TOO_LONG: true,
  WRITE_FAILED: true,
};
/** Codes a reader (not the writer, nor a missing or unreadable file) can give for what a file holds. */
const CONTENT_CODES: readonly RecordingErrorCode[] = (Object.keys(RECORDING_CODES) as RecordingErrorCode[]).filter((code) => !['NOT_FOUND', 'READ_FAILED', 'WRITE_FAILED'].includes(code));
const SOURCE_CODES: readonly SourceErrorCode[] = ['SOURCE_INVALID'];

const fixture = (name: string): string[] => readFileSync(resolve(__dirname, '../fixtures', name), 'utf8').split('\n').filter((line) => line !== '');
const FIXTURES = ['tiny/tiny.skel.jsonl', 'tiny/two-users-truth.skel.jsonl', 'eval-privacy.skel.jsonl', 'default.skel.jsonl', 'occluded-arm.skel.jsonl', 'eval-swap.skel.jsonl'].map(fixture);
const HEADERS = FIXTURES.map((lines) => lines[0]);
const FRAMES = FIXTURES.flatMap((lines) => lines.slice(1, 41));
const TINY = FIXTURES[0];
const TRUTH = FIXTURES[1];

/** A user as the fixtures have it, with another id. */
function userWithId(id: number): Record<string, unknown> {
  const frame = JSON.parse(FRAMES[0]) as { users: Record<string, unknown>[] };
  return { ...frame.users[0], id };
}

function frameWithUsers(users: unknown[]): string {
  return JSON.stringify({ t: 0, frame: 0, users });
}

const withHeaderKey = (key: string, valueText: string): string => `${HEADERS[0].slice(0, -1)},${JSON.stringify(key)}:${valueText}}`;
const withFrameText = (pattern: RegExp, replacement: string): string => FRAMES[0].replace(pattern, replacement);

/** The attacks the issue names, run as the first cases, each once (by index). */
const STRUCTURED: ReadonlyArray<{ what: string; line: () => string }> = [
  { what: '10,000 users in one frame', line: () => frameWithUsers(Array.from({ length: 10_000 }, (_, i) => userWithId(i + 1))) },
  { what: '10,000 users, the last one a duplicate id', line: () => frameWithUsers(Array.from({ length: 10_000 }, (_, i) => userWithId(Math.min(i + 1, 9_999)))) },
  { what: '10,000 users, the last one with 16 joints', line: () => frameWithUsers([...Array.from({ length: 9_999 }, (_, i) => userWithId(i + 1)), { ...userWithId(10_000), joints: new Array(16).fill(null) }]) },
  { what: 'users nested 100,000 arrays deep', line: () => `{"t":0,"frame":0,"users":${nestedArrays(100_000)}}` },
  { what: 'a line of 100,000 nested arrays', line: () => nestedArrays(100_000) },
  { what: 'a line of 100,000 nested objects', line: () => nestedObjects(100_000) },
  { what: 'a joint nested 50,000 objects deep', line: () => withFrameText(/\[[^[\]]*\]/, nestedObjects(50_000)) },
  { what: 'a header extra key nested 100,000 deep', line: () => withHeaderKey('deep', nestedArrays(100_000)) },
  { what: 'a header extra key nested 5,000 objects deep', line: () => withHeaderKey('deep', nestedObjects(5_000)) },
  { what: 'a header extra key nested 20 deep', line: () => withHeaderKey('settings', nestedObjects(20)) },
  { what: 'header extra keys named like Object.prototype members', line: () => withHeaderKey('constructor', '{"a":1}').replace(/}$/, ',"toString":"x","hasOwnProperty":1,"__proto__":{"polluted":true}}') },
  { what: 'a header source of 4 MB', line: () => HEADERS[0].replace(/"source":"[^"]*"/, `"source":"${'s'.repeat(4 * MIB)}"`) },
  { what: 'an unknown frame key holding 2 MB', line: () => withFrameText(/^\{/, `{"note":"${'n'.repeat(2 * MIB)}",`) },
  { what: '2 MB of spaces', line: () => ' '.repeat(2 * MIB) },
  { what: '1 MB of [', line: () => '['.repeat(MIB) },
  { what: 'a string of a million backslash escapes', line: () => `{"t":0,"frame":0,"users":[],"x":"${'\\\\'.repeat(MIB / 2)}"}` },
  { what: 'joints with a million entries', line: () => frameWithUsers([{ ...userWithId(1), joints: new Array(MIB).fill(null) }]) },
  { what: 'truth.corrupt with a million entries', line: () => frameWithUsers([{ ...(JSON.parse(TRUTH[1]) as { users: object[] }).users[0], truth: { positions: new Array(SENSOR_JOINT_COUNT).fill([0, 0, 0]), corrupt: new Array(MIB).fill(0) } }]) },
  ...NUMBER_TEXTS.flatMap((number) => [
    { what: `t = ${number}`, line: () => withFrameText(/"t":[^,]*/, `"t":${number}`) },
    { what: `frame = ${number}`, line: () => withFrameText(/"frame":[^,]*/, `"frame":${number}`) },
    { what: `x = ${number}`, line: () => withFrameText(/"joints":\[\[[^,]*/, `"joints":[[${number}`) },
    { what: `id = ${number}`, line: () => withFrameText(/"id":[^,]*/, `"id":${number}`) },
    { what: `fps = ${number}`, line: () => HEADERS[0].replace(/"fps":[^,]*/, `"fps":${number}`) },
  ]),
  { what: 't = 1e308', line: () => withFrameText(/"t":[^,]*/, '"t":1e308') },
  { what: 'frame = 2^53 − 1', line: () => withFrameText(/"frame":[^,]*/, `"frame":${2 ** 53 - 1}`) },
  { what: 'frame = 2^53', line: () => withFrameText(/"frame":[^,]*/, `"frame":${2 ** 53}`) },
  { what: 'a byte-order mark before the header', line: () => `\ufeff${HEADERS[0]}` },
  { what: 'an empty line', line: () => '' },
  { what: 'a carriage return', line: () => '\r' },
  { what: 'a lone surrogate in the source', line: () => HEADERS[0].replace(/"source":"/, '"source":"\\ud800') },
];

const FRAME_PATHS = ['t', 'frame', 'users', 'users.0', 'users.0.id', 'users.0.state', 'users.0.joints', 'users.0.joints.4', 'users.0.joints.4.3', 'users.0.joints.4.8', 'users.0.truth', 'users.0.truth.positions', 'users.0.truth.positions.2', 'users.0.truth.corrupt', 'users.0.truth.corrupt.0'];
const HEADER_PATHS = ['format', 'version', 'fps', 'units', 'joints', 'joints.0', 'joints.14', 'source'];

/** Sets the value at a dotted path, when the path exists down to its parent. */
function setPath(value: unknown, path: string, next: unknown): void {
  const keys = path.split('.');
  let parent = value as Record<string, unknown>;
  for (const key of keys.slice(0, -1)) {
    if (typeof parent[key] !== 'object' || parent[key] === null) return;
    parent = parent[key] as Record<string, unknown>;
  }
  parent[keys[keys.length - 1]] = next;
}

/** One mutated line from the fixtures. */
function mutatedLine(rng: Rng): { what: string; line: string } {
  const isHeader = rng.next() < 0.15;
  const original = isHeader ? rng.pick(HEADERS) : rng.pick(FRAMES);
  const kind = rng.int(0, 6);
  switch (kind) {
    case 0:
    case 1: {
      const value = JSON.parse(original) as unknown;
      const times = rng.int(1, 3);
      for (let k = 0; k < times; k++) mutateJson(value, rng);
      return { what: `${isHeader ? 'header' : 'frame'}: ${times} structural changes`, line: JSON.stringify(value) };
    }
    case 2:
    case 3: {
      let line = original;
      const times = rng.int(1, 2);
      for (let k = 0; k < times; k++) line = mutateJsonText(line, rng);
      return { what: `${isHeader ? 'header' : 'frame'}: ${times} text changes`, line };
    }
    case 4: {
      const value = JSON.parse(original) as unknown;
      const path = rng.pick(isHeader ? HEADER_PATHS : FRAME_PATHS);
      const next = structuredClone(rng.pick(ODD_VALUES));
      setPath(value, path, next);
      return { what: `${isHeader ? 'header' : 'frame'}.${path} = ${JSON.stringify(next)?.slice(0, 40)}`, line: JSON.stringify(value) };
    }
    case 5: {
      // A key that shadows Object.prototype, or one the format does not know, on the line or on a user.
      const key = rng.pick(['__proto__', 'constructor', 'toString', 'valueOf', 'hasOwnProperty', 'extra', 'format']);
      const valueText = JSON.stringify(rng.pick(ODD_VALUES)) ?? 'null';
      const onUser = !isHeader && rng.next() < 0.5;
      const line = onUser ? original.replace('{"id":', `{${JSON.stringify(key)}:${valueText},"id":`) : `${original.slice(0, -1)},${JSON.stringify(key)}:${valueText}}`;
      return { what: `${onUser ? 'user' : isHeader ? 'header' : 'frame'} key ${key}`, line };
    }
    default:
      // The other kind of line in the other place.
      return { what: isHeader ? 'a frame where a header belongs' : 'a header among frames', line: isHeader ? rng.pick(FRAMES) : rng.pick(HEADERS) };
  }
}

/**
 * What is wrong with a parsed line, or null: it must write back and read again as itself
 * (compared as JSON text, where -0 and 0 are the same number).
 */
function parsedProblem(parsed: ParsedLine): string | null {
  if (parsed.kind === 'header') {
    const written = formatHeaderLine(parsed.header);
    const again = parseHeaderLine(written);
    const keys = (header: typeof again): string[] => Object.keys(header.extra ?? {});
    if (!isDeepStrictEqual(keys(again), keys(parsed.header))) return `header extra keys ${keys(parsed.header).join(', ')} read back as ${keys(again).join(', ')}`;
    return JSON.stringify(again) === JSON.stringify(parsed.header) ? null : `header reads back differently after writing: ${written.slice(0, 200)}`;
  }
  const { frame } = parsed;
  if (!isDeepStrictEqual(Object.keys(frame), ['t', 'frame', 'users'])) return `frame has keys ${Object.keys(frame).join(', ')}`;
  const written = formatFrameLine(frame);
  return JSON.stringify(parseFrameLine(written)) === JSON.stringify(toWrittenFrame(frame)) ? null : `frame reads back differently after writing: ${written.slice(0, 200)}`;
}

const temp = createTempDir('fuzz');
afterAll(() => temp.cleanup());

/** Writes `lines` many megabytes long without holding them in memory: a long line of 'x' after a header. */
function writeLongLineFile(name: string, megabytes: number, withNewline: boolean): string {
  const file = resolve(temp.dir, name);
  const descriptor = openSync(file, 'w');
  writeSync(descriptor, `${TINY[0]}\n${TINY[1]}\n`);
  const block = Buffer.alloc(MIB, 'x');
  for (let k = 0; k < megabytes; k++) writeSync(descriptor, block);
  if (withNewline) writeSync(descriptor, `\n${TINY[2]}\n`);
  closeSync(descriptor);
  return file;
}

/** One mutated recording: the tiny fixtures with some lines changed, other line endings, cuts. */
function mutatedText(rng: Rng): { what: string; text: string } {
  const lines = (rng.next() < 0.5 ? TINY : TRUTH).slice();
  const changes: string[] = [];
  for (let k = rng.int(0, 3); k > 0; k--) {
    const at = rng.int(0, lines.length - 1);
    const { what, line } = rng.next() < 0.3 ? { what: 'lines swapped', line: lines[rng.int(0, lines.length - 1)] } : mutatedLine(rng);
    lines[at] = line.length > 64 * 1024 ? line.slice(0, 64 * 1024) : line;
    changes.push(`line ${at + 1}: ${what}`);
  }
  if (rng.next() < 0.1) {
    lines.splice(rng.int(1, lines.length), 0, rng.pick(['', ' ', '\r']));
    changes.push('blank line');
  }
  const ending = rng.pick(['\n', '\n', '\n', '\r\n', '\r']);
  let text = lines.join(ending) + (rng.next() < 0.8 ? ending : '');
  if (rng.next() < 0.1) {
    text = text.slice(0, rng.int(0, text.length));
    changes.push('cut');
  }
  return { what: `${changes.join('; ') || 'unchanged'}, ${JSON.stringify(ending)} endings`, text };
}

describe('recording readers under fuzzing', () => {
  it(`must parse or refuse with a documented code each of ${LINE_CASES.toLocaleString('en')} mutated lines, writing back whatever they accept`, async () => {
    const findings: FuzzFinding[] = [];
    const outcomes = new Map<string, number>();
    let slowest = { ms: 0, label: '' };
    const before = await settledMemory();
    const started = startTiming();
    const indices = caseIndices(LINE_CASES);
    for (const index of indices) {
      const rng = caseRng('recording-lines', index);
      const { what, line } = index < STRUCTURED.length ? { what: STRUCTURED[index].what, line: STRUCTURED[index].line() } : mutatedLine(rng);
      const label = caseLabel('recording-lines', index, what);
      const context = { file: 'fuzz.skel.jsonl', line: index + 1, previousT: rng.next() < 0.3 ? rng.pick([0, 500, 1e308]) : undefined };
      const entry = rng.pick(['any', 'any', 'header', 'frame'] as const);
      const caseStarted = performance.now();
      try {
        const parsed: ParsedLine = entry === 'header' ? { kind: 'header', header: parseHeaderLine(line, context) } : entry === 'frame' ? { kind: 'frame', frame: parseFrameLine(line, context) } : parseRecordingLine(line, context);
        outcomes.set(parsed.kind, (outcomes.get(parsed.kind) ?? 0) + 1);
        const problem = parsedProblem(parsed);
        if (problem !== null) findings.push({ label, problem: `parsed, but ${problem}` });
      } catch (error) {
        const problem = notCodedError(error, RecordingError, CONTENT_CODES);
        if (problem !== null) findings.push({ label, problem });
        else if ((error as RecordingError).line !== context.line || !(error as RecordingError).message.startsWith(`fuzz.skel.jsonl:${context.line}: `)) findings.push({ label, problem: `the message does not name the line: ${(error as Error).message.slice(0, 120)}` });
        else outcomes.set((error as RecordingError).code, (outcomes.get((error as RecordingError).code) ?? 0) + 1);
      }
      const ms = performance.now() - caseStarted;
      if (ms > slowest.ms) slowest = { ms, label };
    }
    const time = elapsed(started);
    const after = await settledMemory();
    console.log(
      `recording line fuzz: ${indices.length} cases in ${time}; outcomes ${JSON.stringify(Object.fromEntries(outcomes))}; slowest case ${slowest.ms.toFixed(1)} ms (${slowest.label}); ` +
        memoryGrowth(before, after),
    );
    expect(findings.length, describeFindings(findings)).toBe(0);
    if (ONLY_CASE === undefined) for (const outcome of ['header', 'frame', 'BAD_JSON', 'BAD_HEADER', 'BAD_FIELD', 'NOT_MONOTONIC']) expect(outcomes.get(outcome) ?? 0, `no case ended in ${outcome}`).toBeGreaterThan(0);
    // The slowest honest case is the frame of 10,000 users (about 10 MB of JSON).
    expect(slowest.ms, `slowest: ${slowest.label}`).toBeLessThan(1000);
    expect(after.heapUsed - before.heapUsed).toBeLessThan(16 * MIB);
  });

  it(`must read or refuse ${STREAM_CASES} mutated files and streams through the file reader, the replay source and the stdin source`, async () => {
    const findings: FuzzFinding[] = [];
    const outcomes = new Map<string, number>();
    const count = (key: string): void => void outcomes.set(key, (outcomes.get(key) ?? 0) + 1);
    const started = startTiming();

    // Lines far longer than the limit: refused with LINE_TOO_LONG, and memory does not follow the line.
    const longLine = writeLongLineFile('long-line.skel.jsonl', 64, true);
    const endless = writeLongLineFile('endless.skel.jsonl', 64, false);
    const beforeLong = await settledMemory();
    for (const file of [longLine, endless]) {
      const rssBefore = process.memoryUsage.rss();
      const error = await readRecordingFile(file).then(() => undefined, (caught: unknown) => caught);
      const rssGrowth = process.memoryUsage.rss() - rssBefore;
      expect(notCodedError(error, RecordingError, ['LINE_TOO_LONG']), `${file}: ${String(error)}`).toBeNull();
      expect((error as RecordingError).message).toMatch(/:3: line is longer than 1048576 bytes/);
      expect(rssGrowth, `${file}: resident memory grew by ${(rssGrowth / MIB).toFixed(1)} MiB reading a 64 MiB line`).toBeLessThan(24 * MIB);
      const replayError = await createReplaySource(file, { loop: false }).start({ onFrame: () => undefined, onError: () => undefined, onEnd: () => undefined }).then(() => undefined, (caught: unknown) => caught);
      expect(notCodedError(replayError, SourceError, SOURCE_CODES), String(replayError)).toBeNull();
    }
    const afterLong = await settledMemory();
    expect(afterLong.heapUsed - beforeLong.heapUsed).toBeLessThan(8 * MIB);

    const indices = caseIndices(STREAM_CASES);
    for (const index of indices) {
      const rng = caseRng('recording-streams', index);
      const { what, text } = mutatedText(rng);
      const reader = rng.pick(['file', 'file', 'replay', 'stdin'] as const);
      const label = caseLabel('recording-streams', index, `${reader}: ${what}`);
      if (reader === 'stdin') {
        const problem = await stdinProblem(text, rng);
        if (problem !== null) findings.push({ label, problem });
        count('stdin');
        continue;
      }
      const file = temp.write(`case-${index % 8}.skel.jsonl`, text);
      if (reader === 'file') {
        try {
          const { frames } = await readRecordingFile(file);
          const problem = framesProblem(frames);
          if (problem !== null) findings.push({ label, problem: `read, but ${problem}` });
          else count('read');
        } catch (error) {
          const problem = notCodedError(error, RecordingError, CONTENT_CODES);
          if (problem !== null) findings.push({ label, problem });
          else count((error as RecordingError).code);
        }
      } else {
        const source = createReplaySource(file, { loop: false });
        const errors: unknown[] = [];
        try {
          await source.start({ onFrame: () => undefined, onError: (error) => errors.push(error), onEnd: () => undefined });
          count('replay started');
        } catch (error) {
          const problem = notCodedError(error, SourceError, SOURCE_CODES);
          if (problem !== null) findings.push({ label, problem });
          else count('replay refused');
        }
        await source.stop();
        if (errors.length > 0) findings.push({ label, problem: `the replay reported ${String(errors[0])} after it started` });
      }
    }
    const time = elapsed(started);
    console.log(`recording stream fuzz: ${indices.length + 4} cases in ${time}; outcomes ${JSON.stringify(Object.fromEntries(outcomes))}`);
    expect(findings.length, describeFindings(findings)).toBe(0);
    if (ONLY_CASE === undefined) for (const outcome of ['read', 'BAD_JSON', 'BAD_FIELD', 'replay started', 'replay refused', 'stdin']) expect(outcomes.get(outcome) ?? 0, `no case ended in ${outcome}`).toBeGreaterThan(0);
  });
});

/** What is wrong with frames a reader accepted, or null: each valid, `t` not decreasing. */
function framesProblem(frames: readonly RecordedFrame[]): string | null {
  let previousT = -Infinity;
  for (const frame of frames) {
    try {
      validateFrame(frame, {}, {});
    } catch (error) {
      return `frame ${frame.frame} is not valid: ${String(error)}`;
    }
    if (frame.t < previousT) return `t goes back to ${frame.t}`;
    previousT = frame.t;
  }
  return null;
}

/** Streams `text` into a stdin source in random chunks; null when it only emitted valid frames and SOURCE_INVALID errors, and ended. */
async function stdinProblem(text: string, rng: Rng): Promise<string | null> {
  const input = new PassThrough();
  const frames: RecordedFrame[] = [];
  const errors: unknown[] = [];
  let ended = false;
  const source = createStdinSource({ input, maxLineBytes: rng.pick([MAX_RECORDING_LINE_BYTES, 2048]) });
  await source.start({ onFrame: (frame) => frames.push(frame), onError: (error) => errors.push(error), onEnd: () => (ended = true) });
  const bytes = Buffer.from(text, 'utf8');
  for (let at = 0; at < bytes.length; ) {
    const size = rng.int(1, 4096);
    input.write(bytes.subarray(at, at + size));
    at += size;
  }
  input.end();
  for (let wait = 0; !ended && wait < 200; wait++) await new Promise((done) => setImmediate(done));
  await source.stop();
  if (!ended) return 'the stdin source did not end after its input did';
  for (const error of errors) {
    const problem = notCodedError(error, SourceError, SOURCE_CODES);
    if (problem !== null) return `onError got: ${problem}`;
  }
  const problem = framesProblem(frames);
  return problem === null ? null : `emitted a frame that ${problem}`;
}
