/**
 * npm run bench:camera [-- --json] [--model 0|1|both] [VIDEO.mp4 ...]
 *
 * The camera source end to end in headless Chromium on this machine: each video (default: the
 * two clips in ../shared/media) is played as `?source=video` through the page's pose estimator
 * (@mediapipe/pose, from the app's own build), the synthesis worker and the avatar, for one
 * pass of the video after the estimator's first result. Per clip, keyed by the file name
 * without its extension:
 *   frames            images the estimator took during the pass (it takes the newest frame
 *                     whenever it is free; frames that arrive meanwhile are skipped)
 *   detected_rate     of those, the share with a person found
 *   pose_fps          images estimated per second of the pass
 *   frame_to_pose_ms  from the moment an image was taken from the video to the avatar posed
 *                     with its result (Date.now() at capture → pose applied), p50 and p99
 * With --json one object on stdout: {"clips": {NAME: {...}}, "model_complexity": 0,
 * "models": {"0": {"clips": ...}, "1": {...}}} — `clips` is the first model measured (0 unless
 * --model 1); logs go to stderr. Targets on a 2-core machine without a GPU: detected_rate
 * ≥ 0.9, pose_fps ≥ 1.8, frame_to_pose_ms p99 ≤ 1000; with a GPU: pose_fps ≥ 30, p99 ≤ 60.
 */
import { basename, extname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import type { Page } from 'playwright-core';
import type { HotenDebugHook } from '../src/app/debugHook';
import { percentileOf } from '../src/app/latencySamples';
import { type CameraHarness, DEFAULT_VIDEOS, openVideoPage, startCameraHarness } from './cameraPage';

const log = (line: string): void => void process.stderr.write(`[bench:camera] ${line}\n`);

interface ClipResult {
  frames: number;
  detected_rate: number;
  pose_fps: number;
  frame_to_pose_ms: { p50: number; p99: number };
}

type CameraWindow = Window & { __hoten: HotenDebugHook; __hotenCamera: { counters: { processed: number; detected: number; loops: number }; element: HTMLVideoElement } };

const read = (page: Page) =>
  page.evaluate(() => {
    const w = window as unknown as CameraWindow;
    const video = w.__hotenCamera.element;
    return { processed: w.__hotenCamera.counters.processed, detected: w.__hotenCamera.counters.detected, loops: w.__hotenCamera.counters.loops, time: video.currentTime, duration: video.duration, latency: w.__hoten.latency(), poses: w.__hoten.stats().posesReceived, now: performance.now() };
  });

async function measureClip(harness: CameraHarness, video: string, model: 0 | 1): Promise<ClipResult> {
  const name = basename(video, extname(video));
  const page = await openVideoPage(harness, video, `&model=${model}`, log);
  try {
    // One whole pass: from the video's next start to the one after (the estimator warmed up meanwhile).
    const first = await read(page);
    const deadline = Date.now() + (Number.isFinite(first.duration) ? first.duration * 1000 * 3 + 30_000 : 120_000);
    const untilLoop = async (loops: number) => {
      for (;;) {
        const state = await read(page);
        if (state.loops > loops) return state;
        if (Date.now() > deadline) throw new Error(`${name}: the video did not play through within the time allowed`);
        await page.waitForTimeout(100);
      }
    };
    const before = await untilLoop(first.loops);
    const after = await untilLoop(before.loops);
    const frames = after.processed - before.processed;
    const seconds = (after.now - before.now) / 1000;
    const latency = after.latency.slice(Math.max(0, after.latency.length - (after.poses - before.poses)));
    const result: ClipResult = {
      frames,
      detected_rate: frames > 0 ? Number(((after.detected - before.detected) / frames).toFixed(3)) : 0,
      pose_fps: seconds > 0 ? Number((frames / seconds).toFixed(2)) : 0,
      frame_to_pose_ms: { p50: Number(percentileOf(latency, 50).toFixed(1)), p99: Number(percentileOf(latency, 99).toFixed(1)) },
    };
    log(`${name}, model ${model}: ${JSON.stringify(result)} over ${seconds.toFixed(1)} s`);
    return result;
  } finally {
    await page.close();
  }
}

const { values, positionals } = parseArgs({ allowPositionals: true, options: { json: { type: 'boolean' }, model: { type: 'string' } } });
const modelOption = values.model ?? 'both';
if (!['0', '1', 'both'].includes(modelOption)) {
  process.stderr.write(`bench:camera: --model ${modelOption}: use 0, 1 or both\n`);
  process.exit(2);
}
const models: (0 | 1)[] = modelOption === 'both' ? [0, 1] : [Number(modelOption) as 0 | 1];
const videos = positionals.length > 0 ? positionals.map((path) => resolve(path)) : DEFAULT_VIDEOS;
let harness: CameraHarness;
try {
  harness = await startCameraHarness(videos, log);
} catch (error) {
  process.stderr.write(`bench:camera: ${error instanceof Error ? error.message : String(error)}\n`);
  process.exit(2);
}
const byModel: Record<string, { clips: Record<string, ClipResult> }> = {};
try {
  for (const model of models) {
    const clips: Record<string, ClipResult> = {};
    for (const video of videos) clips[basename(video, extname(video))] = await measureClip(harness, video, model);
    byModel[String(model)] = { clips };
  }
} finally {
  await harness.close();
}
const output = { clips: byModel[String(models[0])].clips, model_complexity: models[0], models: byModel };
if (values.json === true) process.stdout.write(`${JSON.stringify(output)}\n`);
else {
  for (const [model, { clips }] of Object.entries(byModel)) {
    for (const [name, clip] of Object.entries(clips)) process.stdout.write(`model ${model} ${name}: ${clip.frames} images, detected ${(clip.detected_rate * 100).toFixed(0)} %, ${clip.pose_fps} poses/s, frame to pose p50 ${clip.frame_to_pose_ms.p50} ms, p99 ${clip.frame_to_pose_ms.p99} ms\n`);
  }
}
