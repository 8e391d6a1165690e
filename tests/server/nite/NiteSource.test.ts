import { rmSync } from 'node:fs';
import { dirname } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { NiteSourceOptions } from '../../../server/nite2/niteSourceOptions';
import { createNiteSource } from '../../../server/sources/NiteSource';
import { type SkeletonSource, SourceError } from '../../../server/sources/SkeletonSource';
import type { RecordedFrame, RecordedJoint, RecordedUser } from '../../../src/recording/recordingTypes';
import {
  buildMockNiteLibrary,
  configureMockNite,
  MOCK_FIRST_FRAME_INDEX,
  MOCK_FRAME_PERIOD_US,
  type MockNiteConfig,
  mockNiteJoint,
  readMockNiteStats,
} from './mockNiteLibrary';

// The live source against the mock libNiTE2.so (mockNite2.c), which plays a fixed sequence
// with the real struct layouts. What this proves and what it cannot: docs/nite2.md.

let libraryPath = '';

beforeAll(() => {
  libraryPath = buildMockNiteLibrary();
});

afterAll(() => {
  // The library stays mapped while loaded; removing its file is fine on Linux.
  if (libraryPath !== '') rmSync(dirname(libraryPath), { recursive: true, force: true });
});

interface Run {
  source: SkeletonSource;
  frames: RecordedFrame[];
  errors: SourceError[];
}

/** Starts a source on the mock and collects what it emits. */
async function startOnMock(config: MockNiteConfig, options: NiteSourceOptions = {}): Promise<Run> {
  configureMockNite(config);
  const source = createNiteSource(libraryPath, options);
  const run: Run = { source, frames: [], errors: [] };
  await source.start({
    onFrame: (frame) => run.frames.push(frame),
    onError: (error) => run.errors.push(error),
    onEnd: () => run.errors.push(new SourceError('SOURCE_FAILED', 'a live source must not end')),
  });
  return run;
}

async function waitFor(condition: () => boolean, timeoutMs = 5000): Promise<void> {
  const deadline = Date.now() + timeoutMs;
  while (!condition()) {
    if (Date.now() > deadline) throw new Error(`condition not met within ${timeoutMs} ms`);
    await new Promise((resolve) => setTimeout(resolve, 5));
  }
}

async function startError(libraryPathOrUndefined: string | undefined, config: MockNiteConfig = {}): Promise<SourceError> {
  configureMockNite(config);
  const source = createNiteSource(libraryPathOrUndefined);
  const events = { onFrame: () => undefined, onError: () => undefined, onEnd: () => undefined };
  const error: unknown = await source.start(events).then(
    () => new Error('start() resolved'),
    (reason: unknown) => reason,
  );
  await source.stop();
  if (!(error instanceof SourceError)) throw error;
  return error;
}

/** The recorded joint the source must produce from the mock's raw joint (default axes). */
function expectedJoint(userId: number, s: number, j: number): RecordedJoint {
  const raw = mockNiteJoint(userId, s, j);
  // Hands and feet (and NiTE's zero quaternion) become identity with qc 0.
  if (raw[8] === 0) return [raw[0], raw[1], raw[2], raw[3], 0, 0, 0, 1, 0];
  return raw;
}

function expectedUser(userId: number, s: number, state: 'tracked' | 'calibrating'): RecordedUser {
  return { id: userId, state, joints: Array.from({ length: 15 }, (_, j) => expectedJoint(userId, s, j)) };
}

/**
 * The mock's sequence as the recording must show it. User 1 is NEW at s = 0 (not yet
 * emitted), calibrates at 1–2 and is tracked from 3; user 3 is NEW at 4, calibrates at 5–6,
 * is tracked at 7–8 and LOST at 9 (emitted once as lost with its s = 8 joints, confidences 0).
 */
function expectedFrame(s: number): RecordedFrame {
  const users: RecordedUser[] = [];
  if (s >= 1) users.push(expectedUser(1, s, s <= 2 ? 'calibrating' : 'tracked'));
  if (s >= 5 && s <= 8) users.push(expectedUser(3, s, s <= 6 ? 'calibrating' : 'tracked'));
  if (s === 9) {
    const joints = expectedUser(3, 8, 'tracked').joints.map((joint): RecordedJoint => (joint === null ? null : [joint[0], joint[1], joint[2], 0, joint[4], joint[5], joint[6], joint[7], 0]));
    users.push({ id: 3, state: 'lost', joints });
  }
  return { t: (s * MOCK_FRAME_PERIOD_US) / 1000, frame: MOCK_FIRST_FRAME_INDEX + s, users };
}

const SEQUENCE_LENGTH = 12;

describe('NiteSource', () => {
  for (const stride of [664, 668] as const) {
    it(`must decode positions, orientations, confidences and states exactly with a ${stride}-byte NiteUserData`, async () => {
      const run = await startOnMock({ stride, delayMs: 2 });
      await waitFor(() => run.frames.length >= SEQUENCE_LENGTH);
      await run.source.stop();
      const stats = readMockNiteStats(libraryPath);
      expect(stats.stride).toBe(stride);
      expect(run.errors).toEqual([]);
      for (let s = 0; s < SEQUENCE_LENGTH; s++) expect(run.frames[s]).toEqual(expectedFrame(s));
      expect(stats.violations).toBe(0);
      expect(stats.outstandingFrames).toBe(0);
      expect(stats.releaseCalls).toBe(stats.readCalls);
    });
  }

  it('must start skeleton tracking for each new user, once', async () => {
    const run = await startOnMock({ delayMs: 2 });
    await waitFor(() => run.frames.length >= SEQUENCE_LENGTH);
    await run.source.stop();
    const stats = readMockNiteStats(libraryPath);
    expect(stats.startTrackingIds).toEqual([1, 3]);
    // User 3 was lost; only user 1 still had tracking running at stop().
    expect(stats.stopTrackingIds).toEqual([1]);
  });

  it('must apply mirror and swapSides to positions, orientations and labels', async () => {
    const run = await startOnMock({ delayMs: 2 }, { mirror: true, swapSides: true });
    await waitFor(() => run.frames.length >= 4);
    await run.source.stop();
    const swap = [0, 1, 3, 2, 5, 4, 7, 6, 8, 10, 9, 12, 11, 14, 13];
    const user = run.frames[3]?.users[0];
    expect(user?.state).toBe('tracked');
    for (let index = 0; index < 15; index++) {
      const [x, y, z, pc, qx, qy, qz, qw, qc] = expectedJoint(1, 3, swap[index]) as number[];
      expect(user?.joints[index]).toEqual([-x + 0, y, z, pc, qx, -qy + 0, -qz + 0, qw, qc]);
    }
  });

  it('must read HOTEN_NITE_MIRROR from the environment', async () => {
    process.env.HOTEN_NITE_MIRROR = '1';
    try {
      const run = await startOnMock({ delayMs: 2 });
      await waitFor(() => run.frames.length >= 4);
      await run.source.stop();
      expect(run.frames[3]?.users[0]?.joints[0]?.[0]).toBe(-expectedJoint(1, 3, 0)![0]);
      expect(run.source.header.source).toContain('mirror on');
    } finally {
      delete process.env.HOTEN_NITE_MIRROR;
    }
  });

  it('must pass the smoothing factor to niteSetSkeletonSmoothing', async () => {
    const run = await startOnMock({ delayMs: 2 }, { smoothing: 0 });
    await run.source.stop();
    const stats = readMockNiteStats(libraryPath);
    expect(stats.smoothingCalls).toBe(1);
    expect(stats.lastSmoothing).toBe(0);
  });

  it('must keep the event loop responsive while niteReadUserTrackerFrame blocks', async () => {
    // Each read blocks 300 ms: on the event loop thread, no tick could come sooner than that.
    // (The bound leaves room for a loaded machine running other test files at the same time.)
    let last = performance.now();
    let longestGap = 0;
    const ticker = setInterval(() => {
      const now = performance.now();
      longestGap = Math.max(longestGap, now - last);
      last = now;
    }, 5);
    try {
      const run = await startOnMock({ delayMs: 300 });
      last = performance.now();
      longestGap = 0;
      await waitFor(() => run.frames.length >= 4);
      await run.source.stop();
    } finally {
      clearInterval(ticker);
    }
    expect(longestGap).toBeLessThan(150);
  });

  it('must reject with NITE_LIBRARY_MISSING naming the path tried and the install guide', async () => {
    const missing = '/nonexistent/hoten/NiTE2/libNiTE2.so';
    const error = await startError(missing);
    expect(error.code).toBe('NITE_LIBRARY_MISSING');
    expect(error.message).toContain(missing);
    expect(error.message).toContain('docs/nite2.md');
  });

  it('must reject with NITE_INIT_FAILED naming the status when niteInitialize fails', async () => {
    const error = await startError(libraryPath, { failInit: true });
    expect(error.code).toBe('NITE_INIT_FAILED');
    expect(error.message).toContain('niteInitialize returned NITE_STATUS_ERROR (1)');
    expect(readMockNiteStats(libraryPath).trackerInitCalls).toBe(0);
  });

  it('must shut NiTE down and reject with NITE_INIT_FAILED when the user tracker cannot start', async () => {
    const error = await startError(libraryPath, { failTracker: true });
    expect(error.code).toBe('NITE_INIT_FAILED');
    expect(error.message).toContain('niteInitializeUserTracker returned NITE_STATUS_ERROR (1)');
    expect(error.message).toContain('NiTE.ini');
    expect(readMockNiteStats(libraryPath).shutdownCalls).toBe(1);
  });

  it('must report NITE_LAYOUT_UNKNOWN for a NiteUserData stride it does not know, and stop reading', async () => {
    const run = await startOnMock({ stride: 672, delayMs: 2 });
    await waitFor(() => run.errors.length > 0);
    const framesAtError = run.frames.length;
    await new Promise((resolve) => setTimeout(resolve, 30));
    await run.source.stop();
    expect(run.errors.map((error) => error.code)).toEqual(['NITE_LAYOUT_UNKNOWN']);
    expect(run.errors[0]?.message).toContain('664');
    expect(run.errors[0]?.message).toContain('668');
    // Frames with one user decode whatever the stride; the first two-user frame (s = 4) stops it.
    expect(framesAtError).toBe(4);
    expect(run.frames).toHaveLength(4);
    const stats = readMockNiteStats(libraryPath);
    expect(stats.outstandingFrames).toBe(0);
    expect(stats.trackerShutdownCalls).toBe(1);
  });

  it('must report SOURCE_FAILED when the sensor stops delivering frames', async () => {
    const run = await startOnMock({ frames: 3, delayMs: 2 });
    await waitFor(() => run.errors.length > 0);
    await run.source.stop();
    expect(run.frames).toHaveLength(3);
    expect(run.errors.map((error) => error.code)).toEqual(['SOURCE_FAILED']);
    expect(run.errors[0]?.message).toContain('niteReadUserTrackerFrame returned NITE_STATUS_ERROR (1)');
  });

  it('must shut down the tracker and NiTE once when stopped twice', async () => {
    const run = await startOnMock({ delayMs: 2 });
    await waitFor(() => run.frames.length >= 2);
    await Promise.all([run.source.stop(), run.source.stop()]);
    await run.source.stop();
    const framesAfterStop = run.frames.length;
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(run.frames).toHaveLength(framesAfterStop);
    const stats = readMockNiteStats(libraryPath);
    expect([stats.trackerShutdownCalls, stats.shutdownCalls, stats.violations, stats.outstandingFrames]).toEqual([1, 1, 0, 0]);
    await expect(run.source.start({ onFrame: () => undefined, onError: () => undefined, onEnd: () => undefined })).rejects.toMatchObject({
      code: 'SOURCE_FAILED',
    });
  });

  it('must resolve stop() on a source that never started', async () => {
    const source = createNiteSource(libraryPath);
    await expect(source.stop()).resolves.toBeUndefined();
    await expect(source.stop()).resolves.toBeUndefined();
  });

  it('must give up waiting for a blocked read, then shut NiTE down once the read returns', async () => {
    const run = await startOnMock({ delayMs: 1000 }, { stopTimeoutMs: 100 });
    await new Promise((resolve) => setTimeout(resolve, 20));
    await expect(run.source.stop()).rejects.toMatchObject({ code: 'SOURCE_FAILED' });
    expect(readMockNiteStats(libraryPath).trackerShutdownCalls).toBe(0);
    await waitFor(() => readMockNiteStats(libraryPath).shutdownCalls === 1, 3000);
    const stats = readMockNiteStats(libraryPath);
    expect([stats.trackerShutdownCalls, stats.violations, stats.outstandingFrames]).toEqual([1, 0, 0]);
    expect(run.frames).toEqual([]);
  });
});
