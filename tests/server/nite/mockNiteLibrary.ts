import { execFileSync } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import koffi from 'koffi';

/**
 * Test helpers around the mock libNiTE2.so (mockNite2.c): building it, configuring it and
 * reading the calls it recorded.
 */

const MOCK_SOURCE = join(dirname(fileURLToPath(import.meta.url)), 'mockNite2.c');

/**
 * Compiles mockNite2.c into a fresh temporary folder and returns the path of libNiTE2.so.
 * gcc is a requirement of the test suite, not an option: without it this throws (the tests
 * fail) rather than skipping.
 */
export function buildMockNiteLibrary(): string {
  const folder = mkdtempSync(join(tmpdir(), 'hoten-nite-mock-'));
  const output = join(folder, 'libNiTE2.so');
  try {
    execFileSync('gcc', ['-std=c11', '-Wall', '-Wextra', '-Werror', '-O2', '-shared', '-fPIC', '-o', output, MOCK_SOURCE], {
      stdio: ['ignore', 'pipe', 'pipe'],
    });
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    const missing = (error as NodeJS.ErrnoException).code === 'ENOENT';
    throw new Error(
      missing
        ? `gcc is required to build the mock libNiTE2.so for these tests (apt-get install gcc): ${detail}`
        : `gcc failed to build ${MOCK_SOURCE}: ${detail}`,
    );
  }
  return output;
}

/** Mock configuration, applied at the next niteInitialize (names as in mockNite2.c). */
export interface MockNiteConfig {
  stride?: 664 | 668 | 672;
  /** Frames before reads start failing; 0 = endless. */
  frames?: number;
  /** How long each read blocks, ms. */
  delayMs?: number;
  failInit?: boolean;
  failTracker?: boolean;
}

let libc: { setenv: (name: string, value: string, overwrite: number) => number; unsetenv: (name: string) => number } | null = null;

/**
 * Sets the mock's variables in the C environment. Through libc rather than process.env: in a
 * worker thread process.env is a JavaScript copy that native code never sees.
 */
export function configureMockNite(config: MockNiteConfig): void {
  if (libc === null) {
    const library = koffi.load('libc.so.6');
    const setenv = library.func('int setenv(const char *name, const char *value, int overwrite)');
    const unsetenv = library.func('int unsetenv(const char *name)');
    libc = { setenv: (n, v, o) => setenv(n, v, o) as number, unsetenv: (n) => unsetenv(n) as number };
  }
  const values: Record<string, string | undefined> = {
    MOCK_NITE_STRIDE: config.stride?.toString(),
    MOCK_NITE_FRAMES: config.frames?.toString(),
    MOCK_NITE_DELAY_MS: config.delayMs?.toString(),
    MOCK_NITE_FAIL_INIT: config.failInit === true ? '1' : undefined,
    MOCK_NITE_FAIL_TRACKER: config.failTracker === true ? '1' : undefined,
  };
  for (const [name, value] of Object.entries(values)) {
    const status = value === undefined ? libc.unsetenv(name) : libc.setenv(name, value, 1);
    if (status !== 0) throw new Error(`could not set ${name} in the C environment`);
  }
}

/** The calls the mock recorded since the last niteInitialize (MockNiteStats in mockNite2.c). */
export interface MockNiteStats {
  initializeCalls: number;
  shutdownCalls: number;
  trackerInitCalls: number;
  trackerShutdownCalls: number;
  readCalls: number;
  releaseCalls: number;
  outstandingFrames: number;
  violations: number;
  startTrackingCalls: number;
  stopTrackingCalls: number;
  smoothingCalls: number;
  stride: number;
  lastSmoothing: number;
  startTrackingIds: number[];
  stopTrackingIds: number[];
}

const MockNiteStatsType = koffi.struct({
  initializeCalls: 'int',
  shutdownCalls: 'int',
  trackerInitCalls: 'int',
  trackerShutdownCalls: 'int',
  readCalls: 'int',
  releaseCalls: 'int',
  outstandingFrames: 'int',
  violations: 'int',
  startTrackingCalls: 'int',
  stopTrackingCalls: 'int',
  smoothingCalls: 'int',
  stride: 'int',
  lastSmoothing: 'float',
  startTrackingIds: koffi.array('int', 8, 'Array'),
  stopTrackingIds: koffi.array('int', 8, 'Array'),
});

/** Reads the mock's call record (loads the same library image the source uses). */
export function readMockNiteStats(libraryPath: string): MockNiteStats {
  const read = koffi.load(libraryPath).func('void mockNiteStats(_Out_ void *out)');
  const buffer = Buffer.alloc(MockNiteStatsType.size);
  read(buffer);
  const stats = koffi.decode(buffer, MockNiteStatsType) as MockNiteStats;
  const recorded = (ids: number[], count: number) => ids.slice(0, Math.min(count, ids.length));
  return { ...stats, startTrackingIds: recorded(stats.startTrackingIds, stats.startTrackingCalls), stopTrackingIds: recorded(stats.stopTrackingIds, stats.stopTrackingCalls) };
}

/** The mock's unit quaternions (x, y, z, w), QUATERNIONS in mockNite2.c. */
const MOCK_QUATERNIONS: readonly [number, number, number, number][] = [
  [0, 0, 0, 1],
  [0.5, 0.5, 0.5, 0.5],
  [0.5, -0.5, 0.5, 0.5],
  [0, 1, 0, 0],
];

/** Joints without orientation in NiTE: hands and feet. */
const WITHOUT_ORIENTATION = new Set([6, 7, 13, 14]);

/**
 * The raw NiTE joint the mock writes for user `userId`, sequence index `s`, NiTE joint `j`
 * (the formulas of mockNite2.c): [x, y, z, pc, qx, qy, qz, qw, qc].
 */
export function mockNiteJoint(userId: number, s: number, j: number): [number, number, number, number, number, number, number, number, number] {
  const x = 100 * j + s + 0.5;
  const y = 1000 - 50 * j + 10 * userId;
  const z = 2000 + 10 * s + 100 * userId;
  const pc = (j % 3) / 2;
  if (WITHOUT_ORIENTATION.has(j)) return [x, y, z, pc, 0, 0, 0, 0, 0];
  const [qx, qy, qz, qw] = MOCK_QUATERNIONS[(s + j + userId) % 4];
  return [x, y, z, pc, qx, qy, qz, qw, j % 2 === 0 ? 1 : 0.5];
}

/** frameIndex and timestamp (µs) of sequence index `s` in the mock. */
export const MOCK_FIRST_FRAME_INDEX = 100;
export const MOCK_FRAME_PERIOD_US = 33_333;
