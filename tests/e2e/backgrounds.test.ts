import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { SCREENSHOT_FOLDER } from './screenshotFolder';
import { type AppPage, openApp } from './appPage';
import { waitForText, waitForValue, waitForVisibility } from './browser';
import { colourDistance, E2E_TEST_TIMEOUT_MS, type E2eSession, startSession } from './e2eSession';

/**
 * Backgrounds for video calls and avatar loading, in a real browser. Each background is
 * captured into docs/screenshots/ (docs/video-calls.md shows them); the files are rewritten
 * on every run, from the current build.
 */
const SCREENSHOTS = SCREENSHOT_FOLDER;

/** A glTF that parses but has no humanoid skeleton: one mesh-less node. */
const NOT_HUMANOID_GLTF = JSON.stringify({ asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ name: 'Box' }] });

describe('backgrounds and avatars (browser)', () => {
  let session: E2eSession;
  let page: Page;

  beforeAll(async () => {
    session = await startSession('tests/fixtures/default.skel.jsonl');
    page = await session.browser.context.newPage();
    await mkdir(SCREENSHOTS, { recursive: true });
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  /** Opens a clean capture view (?ui=0) with `bg`, waits until the avatar is drawn over it. */
  async function capture(bg: string): Promise<AppPage> {
    const app = await openApp(session.browser.context, session.baseUrl, `/?ui=0&bg=${encodeURIComponent(bg)}`, page);
    await app.waitForPose();
    await waitForValue(
      async () => {
        const joints = await app.joints();
        const [corner, chest] = await app.pixels([[4, 4], joints.chest!]);
        return colourDistance(corner, chest) > 30 || corner[3] !== chest[3];
      },
      Boolean,
      10_000,
      `the avatar drawn over bg=${bg}`,
    );
    return app;
  }

  it('must give transparent pixels outside the avatar with bg=transparent', async () => {
    const app = await capture('transparent');
    const joints = await app.joints();
    const [corner, otherCorner, chest, hips] = await app.pixels([[4, 4], [955, 300], joints.chest!, joints.hips!]);
    expect(corner[3]).toBe(0);
    expect(otherCorner[3]).toBe(0);
    expect(chest[3]).toBe(255);
    expect(hips[3]).toBe(255);
    expect(await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor)).toBe('rgba(0, 0, 0, 0)');
    expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe('rgba(0, 0, 0, 0)');
    await page.screenshot({ path: join(SCREENSHOTS, 'background-transparent.png'), omitBackground: true });
    expect(app.problems.consoleErrors).toEqual([]);
  }, E2E_TEST_TIMEOUT_MS);

  it('must fill with chroma green for bg=green', async () => {
    const app = await capture('green');
    const [corner] = await app.pixels([[4, 4]]);
    expect(colourDistance(corner, [0x00, 0xb1, 0x40])).toBeLessThan(4);
    await page.screenshot({ path: join(SCREENSHOTS, 'background-green.png') });
  }, E2E_TEST_TIMEOUT_MS);

  it('must fill with the given colour for bg=#rrggbb', async () => {
    const app = await capture('#336699');
    const [corner] = await app.pixels([[4, 4]]);
    expect(colourDistance(corner, [0x33, 0x66, 0x99])).toBeLessThan(4);
    await page.screenshot({ path: join(SCREENSHOTS, 'background-color.png') });
  }, E2E_TEST_TIMEOUT_MS);

  it('must show the room for bg=room', async () => {
    const app = await capture('room');
    const [wall, floor] = await app.pixels([[4, 4], [4, 535]]);
    expect(wall[3]).toBe(255);
    // Wall and floor are different surfaces.
    expect(colourDistance(wall, floor)).toBeGreaterThan(5);
    await page.screenshot({ path: join(SCREENSHOTS, 'background-room.png') });
  }, E2E_TEST_TIMEOUT_MS);

  it('must show what failed for a broken avatar URL and keep the default avatar', async () => {
    const app = await openApp(session.browser.context, session.baseUrl, '/?avatar=/no-such-avatar.glb', page);
    await app.waitForPose();
    const state = await app.state();
    expect(state.avatar).toMatchObject({ status: 'ready', source: 'avatar.glb', kind: 'hoten', lastError: 'LOAD_FAILED' });
    const text = await waitForText(page, '.message[data-kind="error"]', /Could not use the avatar "no-such-avatar\.glb"/);
    expect(text).toMatch(/HTTP 404/);
    expect(text).toMatch(/Showing the default avatar instead/);
    await waitForVisibility(page, '.message[data-kind="error"]', true);
  }, E2E_TEST_TIMEOUT_MS);

  it('must say so, and stop the socket, when the renderer\'s code cannot be loaded', async () => {
    // A page of its own: the renderer's chunk (startView-*.js, fetched after the page's small
    // first module has started the worker and the socket) is refused by the network.
    const broken = await session.browser.context.newPage();
    try {
      await broken.route(/\/assets\/startView-[^/]*\.js$/, (route) => route.abort('connectionrefused'));
      await broken.goto(new URL('/', session.baseUrl).href);
      const text = await waitForText(broken, '.message[data-kind="error"]', /The page could not load its renderer/, 20_000);
      expect(text).toMatch(/Reload the page/);
      await waitForVisibility(broken, '.message[data-kind="error"]', true);
      await waitForText(broken, '#status-text', /^Stopped/, 10_000);
    } finally {
      await broken.close();
    }
  }, E2E_TEST_TIMEOUT_MS);

  /** The page of the drop tests (loaded once for both). */
  let dropPage: AppPage | null = null;

  it('must refuse a dropped file that is not a humanoid and keep the current avatar', async () => {
    const app = await openApp(session.browser.context, session.baseUrl, '/', page);
    dropPage = app;
    await app.waitForPose();
    await dropFile(page, 'box.gltf', NOT_HUMANOID_GLTF, 'model/gltf+json');
    const text = await waitForText(page, '.message[data-kind="error"]', /Could not use the avatar "box\.gltf"/, 10_000);
    expect(text).toMatch(/The current avatar stays/);
    const state = await app.state();
    expect(state.avatar).toMatchObject({ status: 'ready', source: 'avatar.glb', lastError: 'NOT_HUMANOID' });
    await dropFile(page, 'notes.txt', 'hello', 'text/plain');
    await waitForText(page, '.message[data-kind="error"]', /\.txt file, which is not supported/, 10_000);
  }, E2E_TEST_TIMEOUT_MS);

  it('must load a dropped .glb humanoid', async () => {
    // The page of the previous test, with the default avatar still on screen.
    const app = dropPage ?? (await openApp(session.browser.context, session.baseUrl, '/', page));
    await app.waitForPose();
    await page.evaluate(async () => {
      const bytes = await (await fetch('/avatar.glb')).arrayBuffer();
      const transfer = new DataTransfer();
      transfer.items.add(new File([bytes], 'my-avatar.glb', { type: 'model/gltf-binary' }));
      window.dispatchEvent(new DragEvent('dragenter', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    });
    await waitForValue(async () => (await app.state()).avatar.source, (source) => source === 'my-avatar.glb', 10_000, 'the dropped avatar on screen');
    await waitForVisibility(page, '#drop-zone', false);
    expect(app.problems.pageErrors).toEqual([]);
    // The dropped file is read from a blob: under the bridge's Content-Security-Policy.
    expect(app.problems.consoleErrors.filter((line) => /Content Security Policy/i.test(line))).toEqual([]);
  }, E2E_TEST_TIMEOUT_MS);

  it('must run under the bridge\'s Content-Security-Policy, and name --allow-connect when it blocks an avatar from another site', async () => {
    const csp = (await (await fetch(new URL('/', session.baseUrl)))).headers.get('content-security-policy');
    expect(csp).toContain("script-src 'self'");
    const app = await openApp(session.browser.context, session.baseUrl, '/?avatar=https://models.invalid/ann.glb');
    try {
      await app.waitForPose();
      const text = await waitForText(app.page, '.message[data-kind="error"]:has-text("security policy")', /security policy blocked a request/, 10_000);
      expect(text).toContain('--allow-connect https://models.invalid');
      expect((await app.state()).avatar).toMatchObject({ status: 'ready', source: 'avatar.glb' });
      // The page's own code, its worker, the avatar and the database broke no rule: the only report is the blocked avatar.
      const reports = app.problems.consoleErrors.filter((line) => /Content Security Policy/i.test(line));
      expect(reports.length).toBeGreaterThan(0);
      expect(reports.every((line) => line.includes('models.invalid'))).toBe(true);
      expect(app.problems.pageErrors).toEqual([]);
    } finally {
      await app.page.close();
    }
  }, E2E_TEST_TIMEOUT_MS);
});

/** Drops a file made of `text` onto the page, as a person dragging it from the desktop would. */
async function dropFile(page: Page, name: string, text: string, type: string): Promise<void> {
  await page.evaluate(
    ([fileName, content, mime]) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([content], fileName, { type: mime }));
      window.dispatchEvent(new DragEvent('dragenter', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      window.dispatchEvent(new DragEvent('dragover', { dataTransfer: transfer, bubbles: true, cancelable: true }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    },
    [name, text, type] as const,
  );
}
