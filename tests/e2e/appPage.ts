import type { BrowserContext, Page } from 'playwright-core';
import type { DebugPose, DebugState, HotenDebugHook } from '../../src/app/debugHook';
import type { StatsSnapshot } from '../../src/app/frameStats';
import type { CanonicalBoneName } from '../../src/skeleton/canonicalSkeleton';
import { type PageProblems, waitForValue, watchPage } from './browser';

/** Time the page gets to connect, load the avatar and the database, and pose the avatar. */
export const FIRST_POSE_TIMEOUT_MS = 45_000;

type HookWindow = Window & { __hoten?: HotenDebugHook };

export interface AppPage {
  readonly page: Page;
  readonly problems: PageProblems;
  state(): Promise<DebugState>;
  pose(): Promise<DebugPose | null>;
  stats(): Promise<StatsSnapshot & { droppedFrames: number }>;
  joints(): Promise<Partial<Record<CanonicalBoneName, [number, number]>>>;
  /** RGBA of the canvas at CSS pixel positions (read through a 2D copy of the WebGL canvas). */
  pixels(points: readonly (readonly [number, number])[]): Promise<[number, number, number, number][]>;
  /** Waits until a worker pose is on screen. */
  waitForPose(): Promise<DebugPose>;
}

/** Opens the app at `baseUrl` + `query` in a new page of `context` and waits for the debug hook. */
export async function openApp(context: BrowserContext, baseUrl: string, query = '', page?: Page): Promise<AppPage> {
  const target = page ?? (await context.newPage());
  const problems = watchPage(target);
  await target.goto(new URL(query, baseUrl).href);
  await target.waitForFunction(() => (window as HookWindow).__hoten !== undefined, undefined, { timeout: 30_000 });
  const app: AppPage = {
    page: target,
    problems,
    state: () => target.evaluate(() => (window as HookWindow).__hoten!.state()),
    pose: () => target.evaluate(() => (window as HookWindow).__hoten!.pose()),
    stats: () => target.evaluate(() => (window as HookWindow).__hoten!.stats()),
    joints: () => target.evaluate(() => (window as HookWindow).__hoten!.joints()),
    pixels: (points) =>
      target.evaluate((list) => {
        const canvas = document.getElementById('view') as HTMLCanvasElement;
        const copy = document.createElement('canvas');
        copy.width = canvas.width;
        copy.height = canvas.height;
        const context2d = copy.getContext('2d')!;
        context2d.drawImage(canvas, 0, 0);
        const scale = canvas.width / canvas.clientWidth;
        return list.map(([x, y]) => Array.from(context2d.getImageData(Math.round(x * scale), Math.round(y * scale), 1, 1).data) as [number, number, number, number]);
      }, points as [number, number][]),
    waitForPose: async () => {
      try {
        return (await waitForValue(() => app.pose(), (value) => value !== null, FIRST_POSE_TIMEOUT_MS, 'a posed frame')) as DebugPose;
      } catch (error) {
        const state = await app.state();
        throw new Error(`${(error as Error).message}; page state ${JSON.stringify(state)}; console errors ${JSON.stringify(problems.consoleErrors)}; page errors ${JSON.stringify(problems.pageErrors)}`);
      }
    },
  };
  return app;
}
