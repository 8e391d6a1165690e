import { readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import { RecordingError } from '../../src/recording/RecordingError';
import { createRecordingFileWriter } from '../../src/recording/RecordingFileWriter';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { createTempDir } from './testFiles';

const temp = createTempDir('writer');
afterAll(() => temp.cleanup());

describe('RecordingFileWriter', () => {
  it('must round-trip the fixture through writer and reader', async () => {
    const source = await readRecordingFile('tests/fixtures/tiny/two-users-truth.skel.jsonl');
    const file = `${temp.dir}/copy.skel.jsonl`;
    const writer = await createRecordingFileWriter(file, source.header);
    for (const frame of source.frames) writer.write(frame);
    await writer.close();
    expect(writer.framesWritten).toBe(3);
    expect(await readRecordingFile(file)).toEqual(source);
    expect(readFileSync(file, 'utf8')).toBe(readFileSync('tests/fixtures/tiny/two-users-truth.skel.jsonl', 'utf8'));
  });

  it('must refuse invalid and backwards frames without writing them', async () => {
    const source = await readRecordingFile('tests/fixtures/tiny/tiny.skel.jsonl');
    const file = `${temp.dir}/guarded.skel.jsonl`;
    const writer = await createRecordingFileWriter(file, source.header);
    writer.write(source.frames[2]);
    expect(() => writer.write(source.frames[1])).toThrowError(expect.objectContaining({ code: 'NOT_MONOTONIC' }) as Error);
    const broken = { ...source.frames[3], users: [{ ...source.frames[3].users[0], joints: source.frames[3].users[0].joints.slice(0, 3) }] } as RecordedFrame;
    expect(() => writer.write(broken)).toThrowError(RecordingError);
    writer.write(source.frames[3]);
    await writer.close();
    expect((await readRecordingFile(file)).frames.map((frame) => frame.frame)).toEqual([2, 3]);
  });

  it('must reject with WRITE_FAILED when the file cannot be created', async () => {
    const source = await readRecordingFile('tests/fixtures/tiny/tiny.skel.jsonl');
    await expect(createRecordingFileWriter(`${temp.dir}/no/such/dir.skel.jsonl`, source.header)).rejects.toMatchObject({ code: 'WRITE_FAILED' });
  });
});
