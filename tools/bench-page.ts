import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { startBridge } from '../server/bridge';
import { createReplaySource } from '../server/sources/ReplaySource';
import type { HotenDebugHook } from '../src/app/debugHook';
import { percentileOf } from '../src/app/latencySamples';
import { buildApp } from './appBuild';
import { REPO_ROOT } from './repoPaths';

/**
 * npm run bench:page [-- --json] [--runs 3] [--seconds 10] [--width 1280 --height 720] [--static DIR]
 *
 * The browser app end to end on this machine: builds the app (vite, into a temporary
 * directory, unless --static names a build), starts the bridge replaying the default fixture,
 * opens the page in headless chromium and measures, through window.__hoten:
 *
 *   first_posed_frame_ms      navigation start → the first display frame that applied a worker
 *                             pose has been drawn (its requestAnimationFrame callback, render
 *                             included, returned)
 *   main_thread_ms_per_frame  main-thread time spent on poses and frames (applying each pose as it
 *                             arrives, and the requestAnimationFrame callback: sample, apply,
 *                             render) per posed display frame, mean over `seconds` after a 2 s warm-up
 *   sensor_to_pose_ms         bridge sentAt → the worker's pose applied to the avatar on the main
 *                             thread (Date.now() − sentAt once applied, same clock), p50 and p99
 *                             over the same window; only the wait for the display's next frame
 *                             (which draws it) is left out
 *
 * The browser is started with a new profile (nothing cached, no compiled shaders) and first
 * shows a plain page for BROWSER_SETTLE_MS, as a user's browser has before they open the app:
 * a browser's own start (its GPU process, its compositor's shaders) is not the page's load.
 * The app then opens in a new tab. Each of `runs` runs has a browser and profile of its own;
 * the first posed frame printed is their median, the other two figures pool the runs'
 * samples (every run is logged on stderr).
 *
 * Prints one JSON object on stdout (with --json; otherwise a short table); logs go to stderr.
 * Targets on localhost: first posed frame < 1.5 s, main thread < 4 ms per frame, p99 < 10 ms.
 */

const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];
const FIXTURE = 'tests/fixtures/default.skel.jsonl';
const WARM_UP_MS = 2000;
const FIRST_POSE_TIMEOUT_MS = 60_000;
/** How long the browser shows a plain page before the app is opened, ms. */
const BROWSER_SETTLE_MS = 1000;
const PLAIN_PAGE = 'data:text/html,<!doctype html><title>start</title><body style="background:%23202428;color:%23eee;font:16px sans-serif"><p>Browser started.</p></body>';

type HookWindow = Window & { __hoten?: HotenDebugHook };

const log = (line: string): void => void process.stderr.write(`[bench:page] ${line}\n`);

interface BenchResult {
  first_posed_frame_ms: number;
  main_thread_ms_per_frame: number;
  sensor_to_pose_ms: { p50: number; p99: number };
}


const round = (value: number, digits = 2): number => Number(value.toFixed(digits));

/** One run's figures: a new browser and profile, the app opened once. */
interface RunResult {
  firstPosedMs: number;
  mainThreadMs: number;
  frames: number;
  /** Sensor-to-pose samples of the measurement window, ms. */
  latency: number[];
}

interface RunOptions {
  url: string;
  seconds: number;
  width: number;
  height: number;
}

async function measureOnce(options: RunOptions, run: string): Promise<RunResult> {
  const profile = await mkdtemp(join(tmpdir(), 'hoten-bench-profile-'));
  const cleanup: (() => Promise<void>)[] = [async () => rm(profile, { recursive: true, force: true })];
  try {
    const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, viewport: { width: options.width, height: options.height }, deviceScaleFactor: 1 });
    cleanup.unshift(() => context.close());
    const plain = context.pages()[0] ?? (await context.newPage());
    await plain.goto(PLAIN_PAGE);
    await plain.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    await plain.waitForTimeout(BROWSER_SETTLE_MS);
    const page = await context.newPage();
    page.on('console', (message) => {
      if (message.type() === 'error' || message.type() === 'warning') log(`${run} page ${message.type()}: ${message.text()}`);
    });
    page.on('pageerror', (error) => log(`${run} page error: ${error.message}`));

    await page.goto(options.url);
    await page.waitForFunction(() => (window as HookWindow).__hoten?.stats().firstPosedFrameAt != null, undefined, { timeout: FIRST_POSE_TIMEOUT_MS, polling: 50 });
    const firstPosed = await page.evaluate(() => (window as HookWindow).__hoten!.stats().firstPosedFrameAt!);
    const marks = await page.evaluate(() => performance.getEntriesByType('mark').filter((mark) => mark.name.startsWith('hoten:')).map((mark) => `${mark.name.slice(6)} ${mark.startTime.toFixed(0)}`));
    log(`${run} first posed frame ${firstPosed.toFixed(0)} ms after navigation start (ms: ${marks.join(', ')}); warming up ${WARM_UP_MS} ms`);
    await page.waitForTimeout(WARM_UP_MS);

    const read = () => page.evaluate(() => {
      const hook = (window as HookWindow).__hoten!;
      const stats = hook.stats();
      return { total: stats.mainThreadMsTotal, frames: stats.framesPosed, poses: stats.posesReceived, dropped: stats.droppedFrames, latency: hook.latency(), roundTrip: [stats.workerRoundTripP50Ms, stats.workerRoundTripP99Ms], workerMs: stats.workerMs };
    });
    const before = await read();
    await page.waitForTimeout(options.seconds * 1000);
    const after = await read();
    const state = await page.evaluate(() => (window as HookWindow).__hoten!.state());

    const frames = after.frames - before.frames;
    if (frames <= 0) throw new Error(`${run}: no frame was posed during the measurement (connection ${state.connection}, worker ${state.worker})`);
    // The ring keeps the last 4096 samples (over two minutes at 30 Hz): the new ones are its tail.
    const latency = after.latency.slice(Math.max(0, after.latency.length - (after.poses - before.poses)));
    const result: RunResult = { firstPosedMs: firstPosed, mainThreadMs: after.total - before.total, frames, latency };
    log(
      `${run} ${frames} posed display frames (${(frames / options.seconds).toFixed(1)} fps), ${after.poses - before.poses} poses, ${after.dropped - before.dropped} frames dropped before the worker; ` +
        `main thread ${(result.mainThreadMs / frames).toFixed(2)} ms/frame; sensor-to-pose p50 ${percentileOf(latency, 50)} p99 ${percentileOf(latency, 99)} ms, ` +
        `worker round trip since the page opened (frame on the main thread → pose back, the start-up included) p50 ${round(after.roundTrip[0], 1)} p99 ${round(after.roundTrip[1], 1)} ms; worker ${after.workerMs.toFixed(2)} ms per frame; avatar ${state.avatar.source}`,
    );
    return result;
  } finally {
    for (const step of cleanup) {
      await step().catch((error: unknown) => log(`cleanup: ${error instanceof Error ? error.message : String(error)}`));
    }
  }
}

/** Median of the first posed frames; main-thread time and latency samples pooled over the runs. */
function combine(runs: readonly RunResult[]): BenchResult {
  const firsts = runs.map((run) => run.firstPosedMs);
  const latency = runs.flatMap((run) => run.latency);
  const mainMs = runs.reduce((sum, run) => sum + run.mainThreadMs, 0);
  const frames = runs.reduce((sum, run) => sum + run.frames, 0);
  return {
    first_posed_frame_ms: round(percentileOf(firsts, 50), 1),
    main_thread_ms_per_frame: round(mainMs / frames, 3),
    sensor_to_pose_ms: { p50: round(percentileOf(latency, 50), 1), p99: round(percentileOf(latency, 99), 1) },
  };
}

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      json: { type: 'boolean' },
      runs: { type: 'string', default: '3' },
      seconds: { type: 'string', default: '10' },
      width: { type: 'string', default: '1280' },
      height: { type: 'string', default: '720' },
      static: { type: 'string' },
    },
    strict: true,
  });
  const runs = Number(values.runs);
  const seconds = Number(values.seconds);
  const width = Number(values.width);
  const height = Number(values.height);
  if (!Number.isInteger(runs) || runs < 1 || runs > 20) throw new Error('--runs must be a whole number from 1 to 20');
  if (!(seconds > 0) || !(width > 0) || !(height > 0)) throw new Error('--seconds, --width and --height must be positive numbers');
  if (!existsSync(CHROMIUM)) throw new Error(`chromium is missing at ${CHROMIUM}: run \`apt-get install chromium\``);

  const temporary = values.static === undefined ? await mkdtemp(join(tmpdir(), 'hoten-bench-page-')) : null;
  const staticRoot = values.static === undefined ? join(temporary!, 'dist') : resolve(values.static);
  let cleanup: (() => Promise<void>)[] = [];
  if (temporary !== null) cleanup.push(async () => rm(temporary, { recursive: true, force: true }));
  try {
    if (temporary !== null) buildApp(staticRoot, log);
    const bridge = await startBridge({ port: 0, staticRoot, source: createReplaySource(join(REPO_ROOT, FIXTURE), { loop: true }), log: (line) => log(`bridge: ${line}`) });
    cleanup = [() => bridge.close(), ...cleanup];
    log(`bridge on ${bridge.url}, replaying ${FIXTURE}; ${runs} run(s) of ${seconds} s, each in a new browser with a new profile`);
    const results: RunResult[] = [];
    for (let run = 1; run <= runs; run++) results.push(await measureOnce({ url: bridge.url, seconds, width, height }, `run ${run}/${runs}:`));
    const result = combine(results);
    log(`first posed frames ${results.map((run) => run.firstPosedMs.toFixed(0)).join(', ')} ms (median reported); ${width}×${height}`);
    if (values.json === true) {
      process.stdout.write(`${JSON.stringify(result)}\n`);
    } else {
      process.stdout.write(
        `first posed frame      ${result.first_posed_frame_ms} ms, median of ${runs} (target < 1500)\n` +
          `main thread per frame  ${result.main_thread_ms_per_frame} ms (target < 4)\n` +
          `sensor to pose         p50 ${result.sensor_to_pose_ms.p50} ms, p99 ${result.sensor_to_pose_ms.p99} ms (target p99 < 10)\n`,
      );
    }
  } finally {
    for (const step of cleanup) {
      await step().catch((error: unknown) => log(`cleanup: ${error instanceof Error ? error.message : String(error)}`));
    }
  }
}

main().catch((error: unknown) => {
  log(error instanceof Error ? error.message : String(error));
  process.exitCode = 1;
});
