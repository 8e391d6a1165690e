import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it, vi } from 'vitest';
import { SynthesisWorkerHandler } from '../../src/worker/synthesisWorkerHandler';
import type { WorkerReply } from '../../src/worker/messages';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import { readSegmentDatabase } from '../../src/database/readSegmentDatabase';
import { DatabaseDownloadError } from '../../src/worker/downloadSegmentDatabase';
import { WARM_UP_FRAMES, WARM_UP_STEP } from '../../src/synthesis/pipelineWarmUp';

const databaseFile = fileURLToPath(new URL('../../public/segments.bin', import.meta.url));
const recording = parseRecordingText(readFileSync(fileURLToPath(new URL('../fixtures/eval-mixed.skel.jsonl', import.meta.url)), 'utf8'));

function databaseBuffer(): ArrayBuffer {
  const bytes = readFileSync(databaseFile);
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
}

function harness(download?: (url: string) => Promise<ArrayBuffer>) {
  const replies: { reply: WorkerReply; transfer?: Transferable[] }[] = [];
  const handler = new SynthesisWorkerHandler((reply, transfer) => replies.push({ reply, transfer }), download);
  return { handler, replies, last: () => replies[replies.length - 1].reply };
}

/** A download that the test finishes by hand. */
function manualDownload() {
  const urls: string[] = [];
  let finish: ((database: ArrayBuffer) => void) | null = null;
  let fail: ((error: Error) => void) | null = null;
  const download = (url: string): Promise<ArrayBuffer> => {
    urls.push(url);
    return new Promise((resolve, reject) => {
      finish = resolve;
      fail = reject;
    });
  };
  return { download, urls, finish: (database: ArrayBuffer) => finish!(database), fail: (error: Error) => fail!(error) };
}

/** Lets the download's promise reactions run. */
const settle = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

function frameMessage(id: number, index = 0) {
  const frame = recording.frames[index];
  // The worker must never read truth: send the user without it.
  const { truth: _truth, ...user } = frame.users[0];
  return { type: 'frame' as const, id, t: frame.t, users: [user], receivedAt: 1, sentAt: 2 };
}

describe('SynthesisWorkerHandler', () => {
  it('must answer init with the database size', () => {
    const { handler, last } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    const reply = last();
    expect(reply.type).toBe('ready');
    if (reply.type !== 'ready') return;
    expect(reply.id).toBe(1);
    const shipped = readSegmentDatabase(databaseBuffer());
    expect(shipped.segments).toBeGreaterThan(1000);
    expect(reply.frames).toBe(shipped.frames);
    expect(reply.segments).toBe(shipped.segments);
  });

  it('must reject a database that is not an ArrayBuffer or is corrupt, with BAD_DATABASE', () => {
    const { handler, replies } = harness();
    handler.handle({ type: 'init', id: 1, database: 'segments.bin' });
    const garbled = databaseBuffer();
    new Uint8Array(garbled).set([0x58, 0x58], 0);
    handler.handle({ type: 'init', id: 2, database: garbled });
    expect(replies.map((r) => r.reply)).toMatchObject([
      { type: 'error', id: 1, code: 'BAD_DATABASE' },
      { type: 'error', id: 2, code: 'BAD_DATABASE', message: expect.stringContaining('HOTENSEG') },
    ]);
  });

  it('must download the database itself for an init with databaseUrl: loading at once, ready once read', async () => {
    const network = manualDownload();
    const { handler, replies } = harness(network.download);
    handler.handle({ type: 'init', id: 1, databaseUrl: 'http://127.0.0.1:8080/segments.bin', config: { privacy: true } });
    expect(network.urls).toEqual(['http://127.0.0.1:8080/segments.bin']);
    expect(replies.map((r) => r.reply)).toEqual([{ type: 'loading', id: 1 }]);
    handler.handle(frameMessage(2));
    expect(replies[1].reply).toMatchObject({ type: 'error', id: 2, code: 'NOT_READY' });
    network.finish(databaseBuffer());
    await settle();
    expect(replies[2].reply).toMatchObject({ type: 'ready', id: 1, frames: readSegmentDatabase(databaseBuffer()).frames });
    handler.handle(frameMessage(3));
    expect(replies[3].reply).toMatchObject({ type: 'pose', id: 3 });
  });

  it('must answer a failed download with DATABASE_UNAVAILABLE and a corrupt one with BAD_DATABASE', async () => {
    const failing = manualDownload();
    const first = harness(failing.download);
    first.handler.handle({ type: 'init', id: 1, databaseUrl: 'http://x/segments.bin' });
    failing.fail(new DatabaseDownloadError('could not download the motion database http://x/segments.bin: HTTP 404'));
    await settle();
    expect(first.last()).toMatchObject({ type: 'error', id: 1, code: 'DATABASE_UNAVAILABLE', message: expect.stringContaining('HTTP 404') });

    const corrupt = manualDownload();
    const second = harness(corrupt.download);
    second.handler.handle({ type: 'init', id: 1, databaseUrl: 'http://x/segments.bin' });
    corrupt.finish(new ArrayBuffer(8));
    await settle();
    expect(second.last()).toMatchObject({ type: 'error', id: 1, code: 'BAD_DATABASE' });
  });

  it('must drop a download that finishes after a dispose', async () => {
    const network = manualDownload();
    const { handler, replies } = harness(network.download);
    handler.handle({ type: 'init', id: 1, databaseUrl: 'http://x/segments.bin' });
    handler.handle({ type: 'dispose', id: 2 });
    network.finish(databaseBuffer());
    await settle();
    expect(replies.map((r) => r.reply.type)).toEqual(['loading', 'disposed']);
    handler.handle(frameMessage(3));
    expect(replies[2].reply).toMatchObject({ type: 'error', id: 3, code: 'NOT_READY' });
  });

  it('must refuse a databaseUrl that is not a string with BAD_MESSAGE', () => {
    const { handler, last } = harness(() => Promise.reject(new Error('must not be called')));
    handler.handle({ type: 'init', id: 1, databaseUrl: 42 });
    expect(last()).toMatchObject({ type: 'error', id: 1, code: 'BAD_MESSAGE' });
  });

  it('must refuse frames and config before init with NOT_READY', () => {
    const { handler, replies } = harness();
    handler.handle(frameMessage(5));
    handler.handle({ type: 'config', id: 6, config: { k: 4 } });
    expect(replies.map((r) => r.reply)).toMatchObject([
      { type: 'error', id: 5, code: 'NOT_READY' },
      { type: 'error', id: 6, code: 'NOT_READY' },
    ]);
  });

  it('must answer each frame with a pose and transfer its buffers', () => {
    const { handler, replies } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    for (let i = 0; i < 10; i++) handler.handle(frameMessage(10 + i, i));
    const poses = replies.slice(1);
    expect(poses).toHaveLength(10);
    for (const [i, { reply, transfer }] of poses.entries()) {
      expect(reply.type).toBe('pose');
      if (reply.type !== 'pose') continue;
      expect(reply.id).toBe(10 + i);
      expect(reply.t).toBe(recording.frames[i].t);
      expect(reply.sentAt).toBe(2);
      expect(reply.truncated).toBe(0);
      expect(reply.people).toHaveLength(1);
      const [person] = reply.people;
      expect(person.userId).toBe(recording.frames[i].users[0].id);
      expect(person.rotations).toHaveLength(BONE_COUNT * 4);
      expect(person.rootPosition).toHaveLength(3);
      expect(person.boneSource).toHaveLength(BONE_COUNT);
      expect(person.sensorPositions).toHaveLength(45);
      expect(person.jointReliable).toHaveLength(15);
      expect(Array.from(person.rotations).every(Number.isFinite)).toBe(true);
      expect(transfer).toContain(person.rotations.buffer);
      expect(reply.workerMs).toBeGreaterThanOrEqual(0);
    }
  });

  it('must answer a bad frame with BAD_FRAME and keep serving', () => {
    const { handler, replies } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    const bad = frameMessage(2);
    const [user] = bad.users;
    handler.handle({ ...bad, users: [{ ...user, joints: user.joints.slice(0, 3) }] });
    handler.handle({ ...bad, id: 3, users: [user, { ...user, id: 2, joints: user.joints.map((j, i) => (i === 4 ? [1, 2, 'x'] : j)) }] });
    handler.handle({ ...frameMessage(4), t: Number.NaN });
    handler.handle({ ...bad, id: 6, users: [{ ...user, id: 0 }] });
    handler.handle({ ...bad, id: 7, users: user });
    handler.handle(frameMessage(5));
    expect(replies.slice(1).map((r) => r.reply)).toMatchObject([
      { type: 'error', id: 2, code: 'BAD_FRAME', message: expect.stringContaining('users[0].joints must be an array of 15 entries') },
      { type: 'error', id: 3, code: 'BAD_FRAME', message: expect.stringContaining('users[1].joints[4]') },
      { type: 'error', id: 4, code: 'BAD_FRAME' },
      { type: 'error', id: 6, code: 'BAD_FRAME', message: expect.stringContaining('users[0].id') },
      { type: 'error', id: 7, code: 'BAD_FRAME', message: expect.stringContaining('users must be an array') },
      { type: 'pose', id: 5 },
    ]);
  });

  it('must accept a frame without users (nobody tracked) and answer with no people', () => {
    const { handler, last } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    handler.handle({ type: 'frame', id: 2, t: 0, users: [], receivedAt: 0 });
    expect(last()).toMatchObject({ type: 'pose', id: 2, people: [], truncated: 0 });
  });

  it('must answer a frame of two people with a pose each, and truncate a crowd to the nearest six', () => {
    const { handler, last } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    const { users: [user] } = frameMessage(2);
    const moved = (id: number, dz: number) => ({ ...user, id, joints: user.joints.map((j) => (j === null ? null : [j[0] + id * 300, j[1], j[2] + dz, ...j.slice(3)])) });
    handler.handle({ type: 'frame', id: 2, t: 0, users: [moved(1, 0), moved(2, 500)], receivedAt: 0 });
    const pair = last();
    if (pair.type !== 'pose') throw new Error(`expected a pose, got ${pair.type}`);
    expect(pair.people.map((p) => p.userId)).toEqual([1, 2]);
    expect(pair.people[1].sensorPositions[0] - pair.people[0].sensorPositions[0]).toBeCloseTo(300, 3);
    const crowd = [1, 2, 3, 4, 5, 6, 7, 8].map((id) => moved(id, id === 3 ? 4000 : id === 6 ? 3000 : 0));
    handler.handle({ type: 'frame', id: 3, t: 33, users: crowd, receivedAt: 0 });
    const truncated = last();
    if (truncated.type !== 'pose') throw new Error(`expected a pose, got ${truncated.type}`);
    expect(truncated.truncated).toBe(2);
    expect(truncated.people.map((p) => p.userId)).toEqual([1, 2, 4, 5, 7, 8]);
  });

  it('must validate config and say which key is wrong', () => {
    const { handler, replies } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer(), config: { privacy: true } });
    handler.handle({ type: 'config', id: 2, config: { k: 0 } });
    handler.handle({ type: 'config', id: 3, config: { speed: 2 } });
    handler.handle({ type: 'config', id: 4, config: { halfLife: 0.2, k: 5, privacy: false } });
    handler.handle({ type: 'config', id: 5, config: 'fast' });
    expect(replies.map((r) => r.reply)).toMatchObject([
      { type: 'ready', id: 1 },
      { type: 'error', id: 2, code: 'BAD_MESSAGE', message: expect.stringContaining('config.k') },
      { type: 'error', id: 3, code: 'BAD_MESSAGE', message: expect.stringContaining('speed') },
      { type: 'error', id: 5, code: 'BAD_MESSAGE' },
    ]);
  });

  it('must answer unknown messages with BAD_MESSAGE and log them', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    const { handler, replies } = harness();
    handler.handle({ type: 'teleport', id: 9 });
    handler.handle('hello');
    handler.handle({ type: 'frame' });
    expect(replies.map((r) => r.reply)).toMatchObject([
      { type: 'error', id: 9, code: 'BAD_MESSAGE', message: expect.stringContaining('teleport') },
      { type: 'error', id: -1, code: 'BAD_MESSAGE' },
      { type: 'error', id: -1, code: 'BAD_MESSAGE' },
    ]);
    expect(warn).toHaveBeenCalledTimes(1);
    warn.mockRestore();
  });

  it('must dispose and then refuse frames', () => {
    const { handler, replies } = harness();
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    handler.handle({ type: 'dispose', id: 2 });
    handler.handle(frameMessage(3));
    expect(replies.map((r) => r.reply)).toMatchObject([
      { type: 'ready', id: 1 },
      { type: 'disposed', id: 2 },
      { type: 'error', id: 3, code: 'NOT_READY' },
    ]);
  });

  it('must warm the pipeline up between messages until the first frame, then stop', async () => {
    const queue: (() => void)[] = [];
    const replies: WorkerReply[] = [];
    const handler = new SynthesisWorkerHandler((reply) => replies.push(reply), undefined, (run) => queue.push(run));
    handler.handle({ type: 'init', id: 1, database: databaseBuffer() });
    expect(replies[0].type).toBe('ready');
    // Two steps run, then a real frame comes: the warm-up stops and the frame is answered.
    queue.shift()!();
    queue.shift()!();
    expect(handler.warmUpFrames).toBe(2 * WARM_UP_STEP);
    handler.handle(frameMessage(2));
    expect(replies.at(-1)).toMatchObject({ type: 'pose', id: 2 });
    while (queue.length > 0) queue.shift()!();
    expect(handler.warmUpFrames).toBe(2 * WARM_UP_STEP);
    // Without frames it runs to the end.
    const idle = new SynthesisWorkerHandler(() => undefined, undefined, (run) => queue.push(run));
    idle.handle({ type: 'init', id: 1, database: databaseBuffer() });
    while (queue.length > 0) queue.shift()!();
    expect(idle.warmUpFrames).toBe(WARM_UP_FRAMES);
  });
});
