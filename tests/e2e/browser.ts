import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type BrowserContext, chromium, type Page } from 'playwright-core';

/** Debian's chromium; the CI script (.ci/run) installs it when missing. */
export const CHROMIUM_PATH = '/usr/bin/chromium';

/** Flags for headless WebGL 2 through SwiftShader, without background traffic. */
export const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

export interface TestBrowser {
  readonly context: BrowserContext;
  close(): Promise<void>;
}

/**
 * Starts headless chromium with a fresh profile. A missing chromium is a failure, never a
 * skip: the browser tests are part of the suite.
 */
export async function launchBrowser(viewport = { width: 960, height: 540 }, extraArgs: readonly string[] = []): Promise<TestBrowser> {
  if (!existsSync(CHROMIUM_PATH)) {
    throw new Error(`The browser tests need chromium at ${CHROMIUM_PATH}, and it is not installed. Run \`apt-get install chromium\` (the CI script .ci/run installs it).`);
  }
  const profile = await mkdtemp(join(tmpdir(), 'hoten-e2e-profile-'));
  const context = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM_PATH, headless: true, args: [...CHROMIUM_ARGS, ...extraArgs], viewport, deviceScaleFactor: 1 });
  return {
    context,
    async close() {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** What a page printed: console errors and uncaught exceptions. */
export interface PageProblems {
  readonly consoleErrors: string[];
  readonly pageErrors: string[];
}

/** Records console errors and uncaught exceptions of `page` from now on. */
export function watchPage(page: Page): PageProblems {
  const problems: PageProblems = { consoleErrors: [], pageErrors: [] };
  page.on('console', (message) => {
    if (message.type() === 'error') problems.consoleErrors.push(message.text());
  });
  page.on('pageerror', (error) => problems.pageErrors.push(error.message));
  return problems;
}

/** Polls `read` in the page until `accept` holds; throws with the last value after timeoutMs. */
export async function waitForValue<T>(read: () => Promise<T>, accept: (value: T) => boolean, timeoutMs: number, what: string): Promise<T> {
  const deadline = Date.now() + timeoutMs;
  let last: T = await read();
  while (!accept(last)) {
    if (Date.now() > deadline) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}; last value: ${JSON.stringify(last)?.slice(0, 400)}`);
    await new Promise((resolveWait) => setTimeout(resolveWait, 50));
    last = await read();
  }
  return last;
}

/** Waits until `selector` is visible (or hidden, with visible = false); throws after timeoutMs. */
export async function waitForVisibility(page: Page, selector: string, visible: boolean, timeoutMs = 3000): Promise<void> {
  await waitForValue(() => page.locator(selector).isVisible(), (value) => value === visible, timeoutMs, `${selector} to be ${visible ? 'visible' : 'hidden'}`);
}

/** Waits until the text of `selector` matches `pattern`; returns it. */
export async function waitForText(page: Page, selector: string, pattern: RegExp, timeoutMs = 3000): Promise<string> {
  return waitForValue(async () => (await page.locator(selector).textContent()) ?? '', (text) => pattern.test(text), timeoutMs, `${selector} text to match ${pattern}`);
}
