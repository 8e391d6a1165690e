import { copyFileSync, existsSync, mkdirSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { basename, join, resolve } from 'node:path';
import { type Browser, chromium, type Page } from 'playwright-core';
import { type BridgeHandle, startBridge } from '../server/bridge';
import { createReplaySource } from '../server/sources/ReplaySource';
import { buildApp } from './appBuild';
import { REPO_ROOT } from './repoPaths';

/**
 * What the camera tools (bench:camera, record:landmarks) share: the app built into a temporary
 * folder with the videos copied beside it under media/ (the page may play only files of its own
 * origin), the bridge serving it, and headless Chromium opening `?source=video&url=media/NAME`.
 */

export const CHROMIUM = '/usr/bin/chromium';
export const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--autoplay-policy=no-user-gesture-required'];
/** The shared clips the tools use by default. */
export const DEFAULT_VIDEOS = ['squats-full-body.mp4', 'thumbs-up-upper-body.mp4'].map((name) => resolve(REPO_ROOT, '../shared/media', name));

export interface CameraHarness {
  readonly bridge: BridgeHandle;
  readonly browser: Browser;
  /** The URL path of a copied video (media/NAME). */
  mediaPath(video: string): string;
  close(): Promise<void>;
}

/** Builds the app, copies the videos next to it and starts the bridge and the browser. Throws when a video is missing. */
export async function startCameraHarness(videos: readonly string[], log: (line: string) => void): Promise<CameraHarness> {
  for (const video of videos) if (!existsSync(video)) throw new Error(`${video}: no such video file`);
  const folder = await mkdtemp(join(tmpdir(), 'hoten-camera-'));
  const staticRoot = join(folder, 'dist');
  buildApp(staticRoot, log);
  mkdirSync(join(staticRoot, 'media'), { recursive: true });
  for (const video of videos) copyFileSync(video, join(staticRoot, 'media', basename(video)));
  const bridge = await startBridge({ port: 0, staticRoot, source: createReplaySource(join(REPO_ROOT, 'tests/fixtures/default.skel.jsonl'), { loop: true }), log: (line) => log(`bridge: ${line}`) });
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
  return {
    bridge,
    browser,
    mediaPath: (video) => `media/${encodeURIComponent(basename(video))}`,
    async close() {
      await browser.close();
      await bridge.close();
      await rm(folder, { recursive: true, force: true });
    },
  };
}

/** Opens the video source page and waits until its pose estimator's first result has posed the avatar. */
export async function openVideoPage(harness: CameraHarness, video: string, query: string, log: (line: string) => void, timeoutMs = 120_000): Promise<Page> {
  const page = await harness.browser.newPage({ viewport: { width: 960, height: 540 } });
  page.on('pageerror', (error) => log(`page error: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') log(`page console error: ${message.text()}`);
  });
  await page.goto(new URL(`/?source=video&url=${harness.mediaPath(video)}${query}`, harness.bridge.url).href);
  const started = Date.now();
  // Polled with evaluate: the page's policy allows no string evaluation (waitForFunction).
  // Until the first image's pose is on the avatar: the estimator's first image takes seconds (it
  // compiles its graph), and its pose must not count as one of the measured frames.
  while (!(await page.evaluate(() => {
    const w = window as unknown as { __hotenCamera?: { counters: { processed: number } }; __hoten?: { stats(): { posesReceived: number } } };
    return (w.__hotenCamera?.counters.processed ?? 0) > 0 && (w.__hoten?.stats().posesReceived ?? 0) > 0;
  }))) {
    if (Date.now() - started > timeoutMs) throw new Error(`${basename(video)}: the pose estimator gave no result within ${timeoutMs / 1000} s`);
    await page.waitForTimeout(250);
  }
  return page;
}
