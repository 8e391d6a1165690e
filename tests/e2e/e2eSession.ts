import { buildAppOnce } from './appBuild';
import { launchBrowser, type TestBrowser } from './browser';
import { type PageBridge, startPageBridge } from './pageBridge';

/**
 * Time for one browser test: a page load with a software renderer compiles its shaders on the
 * CPU, which takes seconds on a busy two-core machine.
 */
export const E2E_TEST_TIMEOUT_MS = 90_000;

/** One test file's setup: the built app, a bridge replaying a fixture, and one browser. */
export interface E2eSession {
  readonly bridge: PageBridge;
  readonly browser: TestBrowser;
  readonly baseUrl: string;
  close(): Promise<void>;
}

/** Builds (or reuses) the app, starts the bridge and the browser. */
export async function startSession(fixture: string, options: { privacy?: boolean; viewport?: { width: number; height: number } } = {}): Promise<E2eSession> {
  const staticRoot = await buildAppOnce();
  const bridge = await startPageBridge(staticRoot, fixture, { privacy: options.privacy });
  let browser: TestBrowser;
  try {
    browser = await launchBrowser(options.viewport);
  } catch (error) {
    await bridge.close();
    throw error;
  }
  return {
    bridge,
    browser,
    baseUrl: bridge.handle.url,
    async close() {
      await browser.close();
      await bridge.close();
    },
  };
}

/** Colour distance between two RGBA pixels (RGB only), 0–441. */
export function colourDistance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
