import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { type Browser, chromium, type Page } from 'playwright-core';
import { createServer, type ViteDevServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { SceneReport, SceneRequest } from './fixtures/scenePage';

/**
 * createScene in a real browser: Debian's chromium, headless, WebGL2 through SwiftShader.
 * Skipped (not failed) on machines without /usr/bin/chromium.
 */
const CHROMIUM = '/usr/bin/chromium';
const ROOT = resolve(__dirname, '../..');

const defaults: SceneRequest = { background: { kind: 'room' }, framing: 'full', mirror: false, rotations: {}, width: 160, height: 120 };

/** RGBA at (x, y) with y counted from the TOP of the image. */
function pixel(report: SceneReport, x: number, y: number): [number, number, number, number] {
  const i = ((report.height - 1 - y) * report.width + x) * 4;
  return [report.pixels[i], report.pixels[i + 1], report.pixels[i + 2], report.pixels[i + 3]];
}

/** Columns (x) of pixels that differ from the top-left corner by more than `tolerance` per channel. */
function foregroundColumns(report: SceneReport, tolerance = 6): number[] {
  const corner = pixel(report, 0, 0);
  const columns: number[] = [];
  for (let y = 0; y < report.height; y++) {
    for (let x = 0; x < report.width; x++) {
      const p = pixel(report, x, y);
      if (p.some((value, c) => Math.abs(value - corner[c]) > tolerance)) columns.push(x);
    }
  }
  return columns;
}

describe('createScene (chromium)', () => {
  it('must find Debian chromium (apt-get install chromium; .ci/run installs it)', () => {
    expect(existsSync(CHROMIUM), `${CHROMIUM} is missing: run apt-get install chromium`).toBe(true);
  });

  let server: ViteDevServer;
  let browser: Browser;
  let page: Page;

  beforeAll(async () => {
    server = await createServer({ root: ROOT, configFile: false, logLevel: 'error', server: { port: 0, host: '127.0.0.1' } });
    await server.listen();
    browser = await chromium.launch({
      executablePath: CHROMIUM,
      args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
    });
    page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto(`${server.resolvedUrls!.local[0]}tests/render/fixtures/scenePage.html`);
    await page.waitForFunction(() => (window as unknown as { sceneReady?: boolean }).sceneReady === true, null, { timeout: 60_000 });
    expect(errors).toEqual([]);
  }, 120_000);

  afterAll(async () => {
    if (page !== undefined) {
      const detached = await page.evaluate(() => (window as unknown as { disposeScene(): Promise<boolean> }).disposeScene());
      expect(detached).toBe(true);
    }
    await browser?.close();
    await server?.close();
  });

  const render = (request: Partial<SceneRequest>): Promise<SceneReport> =>
    page.evaluate((full) => (window as unknown as { renderScene(r: SceneRequest): Promise<SceneReport> }).renderScene(full), { ...defaults, ...request });

  it('must clear a transparent background to alpha 0 and draw the avatar opaque', async () => {
    const report = await render({ background: { kind: 'transparent' } });
    expect(pixel(report, 2, 2)[3]).toBe(0);
    expect(pixel(report, 80, 50)[3]).toBe(255); // the chest, in the middle of a full framing
  });

  it('must clear green to exactly #00b140 and put no floor or shadow under the avatar', async () => {
    const report = await render({ background: { kind: 'green' } });
    for (const [x, y] of [[2, 2], [150, 115], [20, 110]]) {
      const [r, g, b, a] = pixel(report, x, y);
      expect([r, g, b, a]).toEqual([0x00, 0xb1, 0x40, 255]);
    }
  });

  it('must clear a solid colour to that colour', async () => {
    const [r, g, b] = pixel(await render({ background: { kind: 'color', color: '#336699' } }), 2, 2);
    expect([r, g, b]).toEqual([0x33, 0x66, 0x99]);
  });

  it('must draw a room whose floor differs from its wall', async () => {
    const report = await render({ background: { kind: 'room' } });
    const wall = pixel(report, 2, 2);
    const floor = pixel(report, 2, 118);
    expect(wall[3]).toBe(255);
    expect(floor.slice(0, 3)).not.toEqual(wall.slice(0, 3));
  });

  it('must clear the room to the colour three.js draws its wall in (the wall is not drawn)', async () => {
    await render({ background: { kind: 'room' } });
    const { drawn, cleared } = await page.evaluate(() => (window as unknown as { renderWallReference(): Promise<{ drawn: number[]; cleared: number[] }> }).renderWallReference());
    for (let c = 0; c < 3; c++) expect(Math.abs(drawn[c] - cleared[c])).toBeLessThanOrEqual(1);
    expect(cleared[3]).toBe(255);
  });

  it('must show the raised left arm on the other side of the image when mirrored', async () => {
    // Left arm straight up, right arm down. Facing the camera, the avatar's left is image right.
    const rotations: SceneRequest['rotations'] = { leftUpperArm: [0, 0, 1, 90], rightUpperArm: [0, 0, 1, 80] };
    const plain = await render({ background: { kind: 'green' }, rotations });
    const mirrored = await render({ background: { kind: 'green' }, rotations, mirror: true });
    // Only the raised hand reaches the top rows of a full framing.
    const raisedHandColumn = (report: SceneReport): number => {
      const columns = foregroundColumns({ ...report, pixels: report.pixels.slice((report.height - 12) * report.width * 4), height: 12 });
      expect(columns.length).toBeGreaterThan(0);
      return columns.reduce((sum, x) => sum + x, 0) / columns.length;
    };
    expect(raisedHandColumn(plain)).toBeGreaterThan(defaults.width / 2);
    expect(raisedHandColumn(mirrored)).toBeLessThan(defaults.width / 2);
  });

  it('must fill more of the image with the avatar in upper framing than in full framing', async () => {
    const full = foregroundColumns(await render({ background: { kind: 'green' }, framing: 'full' })).length;
    const upper = foregroundColumns(await render({ background: { kind: 'green' }, framing: 'upper' })).length;
    expect(upper).toBeGreaterThan(full * 2);
  });
});
