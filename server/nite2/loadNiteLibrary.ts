import { existsSync, statSync } from 'node:fs';
import koffi, { type LibraryHandle } from 'koffi';
import { SourceError } from '../sources/SkeletonSource';
import { type NiteLibraryCandidate, type NiteSearchContext, niteLibraryCandidates } from './niteLibraryCandidates';

/** Opaque NiteUserTrackerHandle (koffi gives pointers as bigint). */
export type NiteTracker = bigint;
/** Address of a NiteUserTrackerFrame owned by NiTE until it is released. */
export type NiteFramePointer = bigint;

/**
 * The NiTE2 C calls the live source uses, typed. Calls that can block (initialisation opens
 * the device, reading waits for the next depth frame, shutdown joins NiTE's threads) run on
 * koffi's worker threads and return promises; the quick per-user calls are synchronous. The
 * caller serialises all calls: NiTE is never entered from two threads at once.
 */
export interface NiteLibrary {
  /** The path that dlopen accepted. */
  readonly path: string;
  initialize(): Promise<number>;
  shutdown(): Promise<void>;
  initializeUserTracker(): Promise<{ status: number; tracker: NiteTracker | null }>;
  shutdownUserTracker(tracker: NiteTracker): Promise<number>;
  /** Blocks (on a worker thread) until NiTE has the next frame. */
  readUserTrackerFrame(tracker: NiteTracker): Promise<{ status: number; frame: NiteFramePointer | null }>;
  userTrackerFrameRelease(tracker: NiteTracker, frame: NiteFramePointer): number;
  startSkeletonTracking(tracker: NiteTracker, userId: number): number;
  stopSkeletonTracking(tracker: NiteTracker, userId: number): void;
  setSkeletonSmoothing(tracker: NiteTracker, factor: number): number;
}

type KoffiFunction = ReturnType<LibraryHandle['func']>;

/** Runs a koffi function on koffi's worker threads; resolves with its C return value. */
function callOnWorker<T>(fn: KoffiFunction, ...args: unknown[]): Promise<T> {
  return new Promise<T>((resolvePromise, rejectPromise) => {
    fn.async(...args, (error: unknown, result: T) => {
      if (error !== null && error !== undefined) rejectPromise(error);
      else resolvePromise(result);
    });
  });
}

/** The default search context: this process's working directory, environment and file system. */
export function processSearchContext(): NiteSearchContext {
  return {
    cwd: process.cwd(),
    env: process.env,
    isDirectory: (path) => existsSync(path) && statSync(path).isDirectory(),
  };
}

/** dlopen; replaceable so tests of the search do not depend on what the machine has installed. */
export type OpenLibrary = (path: string) => LibraryHandle;

/**
 * Loads the user's libNiTE2.so (never bundled: NiTE2 is not redistributable) and declares
 * the calls. Throws SourceError NITE_LIBRARY_MISSING listing every path tried and why it
 * failed, or when the library lacks one of the calls (not a NiTE2 library).
 */
export function loadNiteLibrary(
  explicitPath?: string,
  context: NiteSearchContext = processSearchContext(),
  openLibrary: OpenLibrary = (path) => koffi.load(path),
): NiteLibrary {
  const candidates = niteLibraryCandidates(explicitPath, context);
  const failures: string[] = [];
  for (const candidate of candidates) {
    const attempt = tryLoad(candidate, openLibrary);
    if (typeof attempt === 'string') {
      failures.push(`  ${describe(candidate)}: ${attempt}`);
      continue;
    }
    return declareCalls(attempt, candidate.path);
  }
  throw new SourceError(
    'NITE_LIBRARY_MISSING',
    `libNiTE2.so could not be loaded. Tried:\n${failures.join('\n')}\n` +
      'NiTE2 is not bundled with this project; install your copy as docs/nite2.md describes, ' +
      'or name it with --source nite2:/path/to/libNiTE2.so.',
  );
}

function describe(candidate: NiteLibraryCandidate): string {
  return candidate.kind === 'loader' ? `${candidate.path} (dynamic loader search: LD_LIBRARY_PATH, ld.so.cache)` : candidate.path;
}

/** The loaded library, or why it could not be loaded. */
function tryLoad(candidate: NiteLibraryCandidate, openLibrary: OpenLibrary): LibraryHandle | string {
  if (candidate.kind === 'file' && !existsSync(candidate.path)) return 'no such file';
  try {
    return openLibrary(candidate.path);
  } catch (error) {
    // dlopen's own reason (missing libOpenNI2.so, wrong architecture, ...) goes into the report.
    return error instanceof Error ? error.message : String(error);
  }
}

function declareCalls(lib: LibraryHandle, path: string): NiteLibrary {
  let fns: Record<string, KoffiFunction>;
  try {
    fns = {
      initialize: lib.func('int niteInitialize(void)'),
      shutdown: lib.func('void niteShutdown(void)'),
      initializeUserTracker: lib.func('int niteInitializeUserTracker(_Out_ void **tracker)'),
      shutdownUserTracker: lib.func('int niteShutdownUserTracker(void *tracker)'),
      startSkeletonTracking: lib.func('int niteStartSkeletonTracking(void *tracker, short userId)'),
      stopSkeletonTracking: lib.func('void niteStopSkeletonTracking(void *tracker, short userId)'),
      setSkeletonSmoothing: lib.func('int niteSetSkeletonSmoothing(void *tracker, float factor)'),
      readUserTrackerFrame: lib.func('int niteReadUserTrackerFrame(void *tracker, _Out_ void **frame)'),
      userTrackerFrameRelease: lib.func('int niteUserTrackerFrameRelease(void *tracker, void *frame)'),
    };
  } catch (error) {
    throw new SourceError(
      'NITE_LIBRARY_MISSING',
      `${path} loaded but is not a usable libNiTE2.so: ${error instanceof Error ? error.message : String(error)} (see docs/nite2.md).`,
    );
  }
  return {
    path,
    initialize: () => callOnWorker<number>(fns.initialize),
    shutdown: () => callOnWorker<void>(fns.shutdown),
    async initializeUserTracker() {
      const out: (bigint | null)[] = [null];
      const status = await callOnWorker<number>(fns.initializeUserTracker, out);
      return { status, tracker: out[0] };
    },
    shutdownUserTracker: (tracker) => callOnWorker<number>(fns.shutdownUserTracker, tracker),
    async readUserTrackerFrame(tracker) {
      const out: (bigint | null)[] = [null];
      const status = await callOnWorker<number>(fns.readUserTrackerFrame, tracker, out);
      return { status, frame: out[0] };
    },
    userTrackerFrameRelease: (tracker, frame) => fns.userTrackerFrameRelease(tracker, frame) as number,
    startSkeletonTracking: (tracker, userId) => fns.startSkeletonTracking(tracker, userId) as number,
    stopSkeletonTracking: (tracker, userId) => {
      fns.stopSkeletonTracking(tracker, userId);
    },
    setSkeletonSmoothing: (tracker, factor) => fns.setSkeletonSmoothing(tracker, factor) as number,
  };
}
