import { describe, expect, it, vi } from 'vitest';
import { MAX_FRAMES_IN_FLIGHT, SynthesisWorkerClient, type WorkerFailure, type WorkerLike } from '../../src/client/synthesisWorkerClient';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';
import type { PoseMessage, WorkerReply, WorkerRequest } from '../../src/worker/messages';

class FakeWorker implements WorkerLike {
  onmessage: WorkerLike['onmessage'] = null;
  onerror: WorkerLike['onerror'] = null;
  onmessageerror: WorkerLike['onmessageerror'] = null;
  readonly posted: { message: WorkerRequest; transfer: Transferable[] }[] = [];
  terminated = false;

  postMessage(message: WorkerRequest, transfer: Transferable[]): void {
    this.posted.push({ message, transfer });
  }

  terminate(): void {
    this.terminated = true;
  }

  reply(message: WorkerReply): void {
    this.onmessage?.({ data: message } as MessageEvent);
  }

  frames(): Extract<WorkerRequest, { type: 'frame' }>[] {
    return this.posted.map((p) => p.message).filter((m): m is Extract<WorkerRequest, { type: 'frame' }> => m.type === 'frame');
  }
}

function pose(id: number): PoseMessage {
  return {
    type: 'pose',
    id,
    t: id,
    receivedAt: 0,
    people: [{ userId: 1, person: 1, rootPosition: new Float32Array(3), rotations: new Float32Array(BONE_COUNT * 4), boneSource: new Uint8Array(BONE_COUNT), sensorPositions: new Float32Array(45), jointReliable: new Uint8Array(15), segment: 3 }],
    truncated: 0,
    workerMs: 1.5,
  };
}

function setup() {
  const worker = new FakeWorker();
  const poses: { pose: PoseMessage; arrivedAt: number }[] = [];
  const failures: WorkerFailure[] = [];
  let ready = 0;
  let clock = 100;
  const client = new SynthesisWorkerClient(worker, { onPose: (p, arrivedAt) => poses.push({ pose: p, arrivedAt }), onError: (f) => failures.push(f), onReady: () => ready++ }, () => clock);
  return { worker, client, poses, failures, ready: () => ready, tick: (ms: number) => (clock += ms) };
}

describe('SynthesisWorkerClient', () => {
  it('must transfer the database with init', () => {
    const { worker, client } = setup();
    const database = new ArrayBuffer(16);
    client.init(database, { privacy: true });
    expect(worker.posted[0].message).toMatchObject({ type: 'init', database, config: { privacy: true } });
    expect(worker.posted[0].transfer).toEqual([database]);
  });

  it('must send a database URL with init, for the worker to download, without a transfer', () => {
    const { worker, client } = setup();
    client.init('http://127.0.0.1:8080/segments.bin', { privacy: false });
    expect(worker.posted[0].message).toEqual({ type: 'init', id: 1, databaseUrl: 'http://127.0.0.1:8080/segments.bin', config: { privacy: false } });
    expect(worker.posted[0].transfer).toEqual([]);
  });

  it('must tell when the worker has answered at all, or give up after the timeout', async () => {
    vi.useFakeTimers();
    try {
      const { worker, client } = setup();
      let started = false;
      void client.whenStarted(500).then(() => (started = true));
      await vi.advanceTimersByTimeAsync(100);
      expect(started).toBe(false);
      worker.reply({ type: 'loading', id: 1 });
      await vi.advanceTimersByTimeAsync(0);
      expect(started).toBe(true);
      // Already answered: at once.
      let again = false;
      void client.whenStarted(500).then(() => (again = true));
      await vi.advanceTimersByTimeAsync(0);
      expect(again).toBe(true);

      const silent = setup();
      let timedOut = false;
      void silent.client.whenStarted(500).then(() => (timedOut = true));
      await vi.advanceTimersByTimeAsync(499);
      expect(timedOut).toBe(false);
      await vi.advanceTimersByTimeAsync(1);
      expect(timedOut).toBe(true);
    } finally {
      vi.useRealTimers();
    }
  });

  it('must hold frames until ready and then send only the newest', () => {
    const { worker, client, ready } = setup();
    client.init(new ArrayBuffer(8));
    client.sendFrame(0, [], 1, 1000);
    client.sendFrame(33, [], 2, 1033);
    expect(worker.frames()).toHaveLength(0);
    worker.reply({ type: 'ready', id: 1, frames: 10, segments: 2 });
    expect(ready()).toBe(1);
    expect(worker.frames().map((f) => [f.t, f.receivedAt, f.sentAt])).toEqual([[33, 2, 1033]]);
    expect(client.droppedFrames).toBe(1);
  });

  it('must keep at most MAX_FRAMES_IN_FLIGHT frames in the worker and drop stale ones', () => {
    const { worker, client, poses, tick } = setup();
    worker.reply({ type: 'ready', id: 1, frames: 10, segments: 2 });
    const sent = MAX_FRAMES_IN_FLIGHT + 3;
    for (let i = 0; i < sent; i++) client.sendFrame(i, [], i);
    expect(worker.frames()).toHaveLength(MAX_FRAMES_IN_FLIGHT);
    expect(client.droppedFrames).toBe(2);
    const [first] = worker.frames();
    tick(4);
    worker.reply(pose(first.id));
    expect(poses[0].arrivedAt).toBe(104);
    expect(worker.frames().map((f) => f.t)).toEqual([...Array.from({ length: MAX_FRAMES_IN_FLIGHT }, (_, i) => i), sent - 1]);
  });

  it('must free a slot when a frame fails, and report the failure', () => {
    const { worker, client, failures } = setup();
    worker.reply({ type: 'ready', id: 1, frames: 10, segments: 2 });
    for (let i = 0; i <= MAX_FRAMES_IN_FLIGHT; i++) client.sendFrame(i, [], i);
    const [first] = worker.frames();
    worker.reply({ type: 'error', id: first.id, code: 'BAD_FRAME', message: 'frame 3: users[0].joints[2] must be null or 9 finite numbers' });
    expect(failures).toEqual([{ code: 'BAD_FRAME', message: 'Synthesis: frame 3: users[0].joints[2] must be null or 9 finite numbers.', fatal: false }]);
    expect(worker.frames()).toHaveLength(MAX_FRAMES_IN_FLIGHT + 1);
  });

  it('must treat a bad database and a crash as fatal, with what to do', () => {
    const { worker, client, failures } = setup();
    worker.reply({ type: 'error', id: 1, code: 'BAD_DATABASE', message: 'bad magic' });
    expect(failures[0]).toMatchObject({ code: 'BAD_DATABASE', fatal: true, message: expect.stringMatching(/npm run build:segments/) });
    worker.reply({ type: 'error', id: 1, code: 'DATABASE_UNAVAILABLE', message: 'could not download the motion database http://x/segments.bin: HTTP 404' });
    expect(failures[1]).toMatchObject({ code: 'DATABASE_UNAVAILABLE', fatal: true, message: expect.stringContaining('HTTP 404') });
    failures.splice(1, 1);
    let prevented = false;
    worker.onerror?.({ message: 'ReferenceError: x is not defined', filename: 'synthesis.worker.js', lineno: 12, preventDefault: () => (prevented = true) } as unknown as ErrorEvent);
    expect(prevented).toBe(true);
    expect(failures[1]).toMatchObject({ code: 'CRASHED', fatal: true, message: expect.stringMatching(/x is not defined \(synthesis\.worker\.js:12\)\. Reload the page/) });
    expect(client.isReady).toBe(false);
  });

  it('must report unreadable replies instead of ignoring them', () => {
    const { worker, failures } = setup();
    worker.onmessage?.({ data: 42 } as MessageEvent);
    worker.onmessageerror?.({} as MessageEvent);
    expect(failures.map((f) => f.code)).toEqual(['BAD_MESSAGE', 'CRASHED']);
  });

  it('must post config and, on dispose, dispose then terminate and send nothing more', () => {
    const { worker, client } = setup();
    worker.reply({ type: 'ready', id: 1, frames: 10, segments: 2 });
    client.configure({ privacy: true });
    client.dispose();
    expect(worker.posted.map((p) => p.message.type)).toEqual(['config', 'dispose']);
    expect(worker.terminated).toBe(true);
    client.sendFrame(0, [], 0);
    client.configure({ k: 5 });
    expect(worker.posted).toHaveLength(2);
    expect(worker.onmessage).toBeNull();
  });
});
