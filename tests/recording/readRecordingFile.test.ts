import { afterAll, describe, expect, it } from 'vitest';
import { RecordingError } from '../../src/recording/RecordingError';
import { openRecording, type OpenRecordingOptions, readRecordingFile } from '../../src/recording/readRecordingFile';
import { createTempDir, frameLine, HEADER_LINE } from './testFiles';

const temp = createTempDir('reader');
afterAll(() => temp.cleanup());

async function readError(file: string, options?: OpenRecordingOptions): Promise<RecordingError> {
  const error = await readRecordingFile(file, options).then(
    () => undefined,
    (caught: unknown) => caught,
  );
  expect(error).toBeInstanceOf(RecordingError);
  return error as RecordingError;
}

describe('openRecording', () => {
  it('must read the header first and then stream every frame', async () => {
    const lines = [HEADER_LINE];
    for (let i = 0; i < 2000; i++) lines.push(frameLine(i * 33.333, i));
    const file = temp.write('long.skel.jsonl', lines.join('\n') + '\n');
    const recording = await openRecording(file);
    expect(recording.header.fps).toBe(30);
    let count = 0;
    for await (const frame of recording) {
      expect(frame.frame).toBe(count);
      count++;
    }
    expect(count).toBe(2000);
  });

  it('must accept the tiny fixtures', async () => {
    const tiny = await readRecordingFile('tests/fixtures/tiny/tiny.skel.jsonl');
    expect(tiny.frames).toHaveLength(5);
    const twoUsers = await readRecordingFile('tests/fixtures/tiny/two-users-truth.skel.jsonl');
    expect(twoUsers.header.extra).toEqual({ clip: 'hand-made', simulator: { seed: 7 } });
    expect(twoUsers.frames[0].users).toHaveLength(2);
  });

  it('must accept CRLF line endings and a missing final newline', async () => {
    const file = temp.write('crlf.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(1, 1)].join('\r\n'));
    expect((await readRecordingFile(file)).frames).toHaveLength(2);
  });

  it('must name the file and the exact line of a bad frame', async () => {
    const lines = [HEADER_LINE];
    for (let i = 0; i < 810; i++) lines.push(frameLine(i, i));
    const badJoints = Array.from({ length: 15 }, (_, j) => (j === 4 ? [1, 2, 3] : null));
    lines.push(JSON.stringify({ t: 900, frame: 810, users: [{ id: 1, state: 'tracked', joints: badJoints }] }));
    const file = temp.write('take.skel.jsonl', lines.join('\n') + '\n');
    const error = await readError(file);
    expect(error.code).toBe('BAD_FIELD');
    expect(error.line).toBe(812);
    expect(error.message).toBe(`${file}:812: users[0].joints[4]: expected 9 numbers or null`);
  });

  it('must report NOT_MONOTONIC across lines', async () => {
    const file = temp.write('back.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(66, 1), frameLine(33, 2)].join('\n'));
    const error = await readError(file);
    expect(error.code).toBe('NOT_MONOTONIC');
    expect(error.message).toBe(`${file}:4: t: 33 is smaller than the previous frame's t (66)`);
  });

  it('must report an empty line in the middle as BAD_JSON', async () => {
    const file = temp.write('gap.skel.jsonl', [HEADER_LINE, frameLine(0, 0), '', frameLine(1, 1)].join('\n'));
    const error = await readError(file);
    expect(error.code).toBe('BAD_JSON');
    expect(error.line).toBe(3);
  });

  it('must report EMPTY, BAD_HEADER, NOT_FOUND and READ_FAILED', async () => {
    expect((await readError(temp.write('empty.skel.jsonl', ''))).code).toBe('EMPTY');
    const badHeader = await readError(temp.write('frame-first.skel.jsonl', frameLine(0, 0) + '\n'));
    expect(badHeader.code).toBe('BAD_HEADER');
    expect(badHeader.message).toMatch(/frame-first\.skel\.jsonl:1: format: expected "skeleton-recording"$/);
    const missing = await readError(`${temp.dir}/missing.skel.jsonl`);
    expect(missing.code).toBe('NOT_FOUND');
    expect(missing.message).toBe(`${temp.dir}/missing.skel.jsonl: file not found`);
    expect((await readError(temp.dir)).code).toBe('READ_FAILED');
  });

  it('must refuse a line longer than the limit with LINE_TOO_LONG naming it, after reading the lines before it', async () => {
    // A valid frame of four users, over 1024 bytes.
    const user = (JSON.parse(frameLine(66, 2)) as { users: object[] }).users[0];
    const long = JSON.stringify({ t: 66, frame: 2, users: [1, 2, 3, 4].map((id) => ({ ...user, id })) });
    expect(long.length).toBeGreaterThan(1024);
    const file = temp.write('long.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(33, 1), long, frameLine(99, 3)].join('\n'));
    const error = await readError(file, { maxLineBytes: 1024 });
    expect(error.code).toBe('LINE_TOO_LONG');
    expect(error.message).toBe(`${file}:4: line is longer than 1024 bytes; every line must be one frame, and a frame is a few kilobytes`);
    // A bad line in front of the long one is the error reported.
    const badFirst = temp.write('bad-then-long.skel.jsonl', [HEADER_LINE, frameLine(0, 0).replace('"tracked"', '"dancing"'), long].join('\n'));
    expect((await readError(badFirst, { maxLineBytes: 1024 })).code).toBe('BAD_FIELD');
    // The same file reads with the default limit (1 MiB).
    expect((await readRecordingFile(file)).frames.map((frame) => frame.frame)).toEqual([0, 1, 2, 3]);
  });

  it('must count CRLF as one line break and a lone CR as one when naming a long line', async () => {
    const long = 'x'.repeat(3000);
    const crlf = temp.write('long-crlf.skel.jsonl', [HEADER_LINE, frameLine(0, 0), long].join('\r\n'));
    expect((await readError(crlf, { maxLineBytes: 2048 })).line).toBe(3);
    const cr = temp.write('long-cr.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(1, 1), long].join('\r'));
    expect((await readError(cr, { maxLineBytes: 2048 })).line).toBe(4);
  });

  it('must refuse a 1 MiB line without a newline by its length, not hold it', async () => {
    const file = temp.write('endless.skel.jsonl', `${HEADER_LINE}\n${'['.repeat(1024 * 1024 + 1)}`);
    const error = await readError(file);
    expect(error.code).toBe('LINE_TOO_LONG');
    expect(error.line).toBe(2);
  });

  it('must accept a header without frames', async () => {
    const file = temp.write('header-only.skel.jsonl', HEADER_LINE + '\n');
    expect((await readRecordingFile(file)).frames).toEqual([]);
  });

  it('must close the file when the consumer stops early', async () => {
    const lines = [HEADER_LINE];
    for (let i = 0; i < 100; i++) lines.push(frameLine(i, i));
    const recording = await openRecording(temp.write('early.skel.jsonl', lines.join('\n')));
    for await (const frame of recording) {
      if (frame.frame === 3) break;
    }
    await recording.close();
  });
});
