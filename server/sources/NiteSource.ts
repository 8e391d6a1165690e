import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { RecordingHeader } from '../../src/recording/recordingTypes';
import { NITE_STATUS, niteStatusName } from '../nite2/niteConstants';
import { loadNiteLibrary, type NiteLibrary, type NiteTracker } from '../nite2/loadNiteLibrary';
import { niteOptionsFromEnv, type NiteSourceOptions } from '../nite2/niteSourceOptions';
import { NiteUserLifecycle } from '../nite2/niteUserLifecycle';
import { readUserTrackerFrame, type NiteFrame } from '../nite2/readUserTrackerFrame';
import { guardEvents, type SkeletonSource, type SkeletonSourceEvents, SourceError, sourceHeader, toSourceError } from './SkeletonSource';

/** NiTE2 tracks at the depth stream's rate: 30 fps on Kinect v1, Xtion and Astra. */
const NITE_FPS = 30;
const DEFAULT_STOP_TIMEOUT_MS = 2000;
const MICROSECONDS_PER_MILLISECOND = 1000;

/**
 * Creates the live skeleton source on the user's own NiTE2 (`--source nite2:PATH`).
 *
 * `libraryPath` names libNiTE2.so (or the folder holding it); without it the loader's path
 * and the usual install folders are searched (see niteLibraryCandidates). `options` override
 * the environment (HOTEN_NITE_MIRROR, HOTEN_NITE_SWAP_SIDES, HOTEN_NITE_SMOOTHING).
 *
 * start() loads the library, initialises NiTE and the user tracker (opening the first sensor
 * OpenNI2 finds) and then reads frames off the event loop thread: read → decode → release →
 * emit. It rejects with NITE_LIBRARY_MISSING, NITE_INIT_FAILED or SOURCE_INVALID. Faults
 * after start go to onError: NITE_LAYOUT_UNKNOWN or a failed read end the reading (call
 * stop() to release the sensor); a failed per-user call does not. A source starts once.
 */
export function createNiteSource(libraryPath?: string, options: NiteSourceOptions = {}): SkeletonSource {
  return new NiteSource(libraryPath, options);
}

class NiteSource implements SkeletonSource {
  private currentHeader: RecordingHeader;
  private library: NiteLibrary | null = null;
  private niteInitialized = false;
  private tracker: NiteTracker | null = null;
  private lifecycle = new NiteUserLifecycle();
  private stopRequested = false;
  private startPromise: Promise<void> | null = null;
  private loopPromise: Promise<void> | null = null;
  private stopPromise: Promise<void> | null = null;
  private events: SkeletonSourceEvents | null = null;

  constructor(
    private readonly libraryPath: string | undefined,
    private readonly options: NiteSourceOptions,
  ) {
    this.currentHeader = sourceHeader(`NiTE2 live sensor (${libraryPath ?? 'libNiTE2.so, searched'})`, NITE_FPS);
  }

  get header(): RecordingHeader {
    return this.currentHeader;
  }

  start(events: SkeletonSourceEvents): Promise<void> {
    if (this.startPromise !== null || this.stopRequested) {
      return Promise.reject(new SourceError('SOURCE_FAILED', 'the NiTE2 source was already started or stopped; create a new one'));
    }
    // A consumer's exception in onFrame is reported, not allowed to stop the sensor.
    const guarded = guardEvents(events);
    this.events = guarded;
    this.startPromise = this.openOrClean(guarded);
    return this.startPromise;
  }

  stop(): Promise<void> {
    this.stopPromise ??= this.close();
    return this.stopPromise;
  }

  /** open(), and on failure whatever it had opened is shut down before start() rejects. */
  private async openOrClean(events: SkeletonSourceEvents): Promise<void> {
    try {
      await this.open(events);
    } catch (error) {
      const failure = toSourceError(error);
      try {
        await this.closeNite();
      } catch (closeError) {
        failure.message += ` (shutting NiTE down afterwards also failed: ${messageOf(closeError)})`;
      }
      throw failure;
    }
  }

  private async open(events: SkeletonSourceEvents): Promise<void> {
    const settings = { ...niteOptionsFromEnv(process.env), ...this.options };
    const axes = { mirror: settings.mirror ?? false, swapSides: settings.swapSides ?? false };
    this.lifecycle = new NiteUserLifecycle(axes);
    const library = loadNiteLibrary(this.libraryPath);
    this.library = library;
    this.currentHeader = sourceHeader(`NiTE2 live sensor (${library.path}; mirror ${axes.mirror ? 'on' : 'off'}, swapSides ${axes.swapSides ? 'on' : 'off'})`, NITE_FPS);

    const initStatus = await library.initialize();
    if (initStatus !== NITE_STATUS.OK) {
      throw new SourceError('NITE_INIT_FAILED', `niteInitialize returned ${niteStatusName(initStatus)}. ${setupHint()}`);
    }
    this.niteInitialized = true;
    if (this.stopRequested) return;

    const { status, tracker } = await library.initializeUserTracker();
    if (status !== NITE_STATUS.OK || tracker === null) {
      throw new SourceError(
        'NITE_INIT_FAILED',
        `niteInitializeUserTracker returned ${niteStatusName(status)}: no sensor was opened, or NiTE could not load its data. ${setupHint()}`,
      );
    }
    this.tracker = tracker;
    if (this.stopRequested) return;

    if (settings.smoothing !== undefined) {
      const smoothingStatus = library.setSkeletonSmoothing(tracker, settings.smoothing);
      if (smoothingStatus !== NITE_STATUS.OK) {
        throw new SourceError('NITE_INIT_FAILED', `niteSetSkeletonSmoothing(${settings.smoothing}) returned ${niteStatusName(smoothingStatus)}`);
      }
    }
    this.loopPromise = this.readLoop(library, tracker, events);
  }

  /** The reading loop. Only this loop calls NiTE while it runs, so calls never overlap. */
  private async readLoop(library: NiteLibrary, tracker: NiteTracker, events: SkeletonSourceEvents): Promise<void> {
    let firstTimestamp: bigint | null = null;
    let lastT = 0;
    try {
      while (!this.stopRequested) {
        const { status, frame } = await library.readUserTrackerFrame(tracker);
        if (status !== NITE_STATUS.OK || frame === null) {
          if (this.stopRequested) return;
          events.onError(
            new SourceError('SOURCE_FAILED', `niteReadUserTrackerFrame returned ${niteStatusName(status)}; the sensor stopped delivering frames. Restart the source.`),
          );
          return;
        }
        let decoded: NiteFrame;
        try {
          decoded = readUserTrackerFrame(frame);
        } finally {
          // Release before anything else can fail: NiTE hands out a bounded number of frames.
          const releaseStatus = library.userTrackerFrameRelease(tracker, frame);
          if (releaseStatus !== NITE_STATUS.OK) {
            events.onError(new SourceError('SOURCE_FAILED', `niteUserTrackerFrameRelease returned ${niteStatusName(releaseStatus)}`));
          }
        }
        if (this.stopRequested) return;

        const update = this.lifecycle.update(decoded.users);
        for (const userId of update.newUserIds) {
          const startStatus = library.startSkeletonTracking(tracker, userId);
          if (startStatus !== NITE_STATUS.OK) {
            events.onError(new SourceError('SOURCE_FAILED', `niteStartSkeletonTracking(user ${userId}) returned ${niteStatusName(startStatus)}`));
          }
        }
        firstTimestamp ??= decoded.timestamp;
        // NiTE timestamps are microseconds; t is ms since the first frame and must never
        // decrease (a replayed .oni file restarts its clock), so it holds at the last value.
        lastT = Math.max(lastT, Number(decoded.timestamp - firstTimestamp) / MICROSECONDS_PER_MILLISECOND);
        events.onFrame({ t: lastT, frame: decoded.frameIndex, users: update.users });
      }
    } catch (error) {
      events.onError(toSourceError(error, 'NiTE2 reading failed'));
    }
  }

  private async close(): Promise<void> {
    this.stopRequested = true;
    if (this.startPromise !== null) {
      // start()'s caller receives its rejection; here we only need start to have finished.
      await this.startPromise.then(noop, noop);
    }
    const loop = this.loopPromise;
    if (loop !== null && !(await finishesWithin(loop, this.options.stopTimeoutMs ?? DEFAULT_STOP_TIMEOUT_MS))) {
      // Shutting NiTE down under a blocked read can crash it: shut down when the read returns.
      const events = this.events;
      void loop.then(() => this.closeNite()).catch((error: unknown) => events?.onError(toSourceError(error)));
      throw new SourceError(
        'SOURCE_FAILED',
        `niteReadUserTrackerFrame did not return within ${this.options.stopTimeoutMs ?? DEFAULT_STOP_TIMEOUT_MS} ms; ` +
          'NiTE will be shut down when it does (the process cannot exit before that)',
      );
    }
    await this.closeNite();
  }

  /** Shuts down the tracker and NiTE, whichever are open. Idempotent. */
  private async closeNite(): Promise<void> {
    const library = this.library;
    if (library === null) return;
    let failure: SourceError | null = null;
    if (this.tracker !== null) {
      const tracker = this.tracker;
      this.tracker = null;
      for (const userId of this.lifecycle.trackingRequestedIds) library.stopSkeletonTracking(tracker, userId);
      const status = await library.shutdownUserTracker(tracker);
      if (status !== NITE_STATUS.OK) failure = new SourceError('SOURCE_FAILED', `niteShutdownUserTracker returned ${niteStatusName(status)}`);
    }
    if (this.niteInitialized) {
      this.niteInitialized = false;
      await library.shutdown();
    }
    if (failure !== null) throw failure;
  }
}

/** NiTE resolves NiTE.ini and its NiTE2/ data folder against the working directory. */
function setupHint(): string {
  const cwd = process.cwd();
  const found = ['NiTE.ini', 'NiTE2'].map((name) => `${name} ${existsSync(join(cwd, name)) ? 'found' : 'missing'}`).join(', ');
  return `Check that a sensor is connected and that OpenNI2 sees it; NiTE looks for NiTE.ini and NiTE2/ in the working directory (${cwd}: ${found}). See docs/nite2.md.`;
}

/** Resolves true when `promise` settles within `ms`, false otherwise. */
async function finishesWithin(promise: Promise<void>, ms: number): Promise<boolean> {
  let timer: NodeJS.Timeout | undefined;
  const timeout = new Promise<boolean>((resolveTimeout) => {
    timer = setTimeout(() => resolveTimeout(false), ms);
  });
  try {
    return await Promise.race([promise.then(() => true, () => true), timeout]);
  } finally {
    clearTimeout(timer);
  }
}


function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

function noop(): void {}
