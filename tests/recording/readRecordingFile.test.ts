import { afterAll, describe, expect, it } from 'vitest';
import { RecordingError } from '../../src/recording/RecordingError';
import { openRecording, readRecordingFile } from '../../src/recording/readRecordingFile';
import { createTempDir, frameLine, HEADER_LINE } from './testFiles';

const temp = createTempDir('reader');
afterAll(() => temp.cleanup());

async function readError(file: string): Promise<RecordingError> {
  const error = await readRecordingFile(file).then(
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
