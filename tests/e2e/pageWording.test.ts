import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startBridge, type BridgeHandle } from '../../server/bridge';
import { createReplaySource } from '../../server/sources/ReplaySource';
import type { HotenDebugHook } from '../../src/app/debugHook';
import { OVERLAY_COLORS, type OverlaySource } from '../../src/app/overlayColors';
import type { UserMessage } from '../../src/app/messageArea';
import { nonHumanoidGlb, splitGlb } from '../render/fixtures/humanoidGlb';
import { buildAppOnce, REPO_ROOT } from './appBuild';
import { type AppPage, openApp } from './appPage';
import { launchBrowser, type TestBrowser, waitForText, waitForValue, waitForVisibility } from './browser';
import { colourDistance, E2E_TEST_TIMEOUT_MS } from './e2eSession';
import { readFileSync } from 'node:fs';

/**
 * What a new user meets on the page, in a real browser: the overlay mirrored with the avatar,
 * its legend in privacy mode, and the words of the messages for an avatar server without CORS,
 * a file of another type, a .gltf without its buffer, a model that is no humanoid and a port
 * the browser refuses.
 */

type HookWindow = Window & { __hoten: HotenDebugHook };

/** Port the browser refuses (the Fetch standard's bad ports); nothing listens there either. */
const UNSAFE_PORT = 1;

/** Overlay class of an sRGB pixel: the nearest overlay colour, or null when none is near. */
function classify(pixel: readonly number[]): OverlaySource | null {
  let best: OverlaySource | null = null;
  let bestDistance = 60;
  for (const source of Object.keys(OVERLAY_COLORS) as OverlaySource[]) {
    const distance = colourDistance(pixel, OVERLAY_COLORS[source].map((c) => c * 255));
    if (distance < bestDistance) {
      best = source;
      bestDistance = distance;
    }
  }
  return best;
}

/** Pixels halfway along bones (from → to, canonical names), read with the projected joints in one task. */
async function boneMidpointPixels(app: AppPage, bones: readonly (readonly [string, string])[]): Promise<number[][]> {
  return app.page.evaluate((pairs) => {
    const joints = (window as unknown as HookWindow).__hoten.joints() as Record<string, [number, number]>;
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d')!;
    context.drawImage(canvas, 0, 0);
    return pairs.map(([from, to]) => {
      const a = joints[from];
      const b = joints[to];
      return Array.from(context.getImageData(Math.round((a[0] + b[0]) / 2), Math.round((a[1] + b[1]) / 2), 1, 1).data);
    });
  }, bones as [string, string][]);
}

/** Waits for a message with `key` and returns it. */
async function waitForMessage(app: AppPage, key: string): Promise<UserMessage> {
  const messages = await waitForValue(() => app.page.evaluate(() => (window as unknown as HookWindow).__hoten.messages()), (list) => list.some((m) => m.key === key), 30_000, `a message "${key}"`);
  return messages.filter((m) => m.key === key).at(-1)!;
}

describe('the page as a new user meets it (browser)', () => {
  let bridge: BridgeHandle;
  let privacyBridge: BridgeHandle;
  let files: Server;
  let filesOrigin: string;
  let corsless: Server;
  let corslessOrigin: string;
  let browser: TestBrowser;

  beforeAll(async () => {
    const staticRoot = await buildAppOnce();
    const gltf = splitGlb(readFileSync(join(REPO_ROOT, 'public/avatar.glb')).buffer as ArrayBuffer).json;
    (gltf.buffers as Array<Record<string, unknown>>)[0].uri = 'model-missing.bin';
    const noHumanoid = Buffer.from(await nonHumanoidGlb());
    // An avatar server with CORS headers; the missing buffer is a 404 with them too.
    files = createServer((request, response) => {
      response.setHeader('Access-Control-Allow-Origin', '*');
      if (request.url === '/notes.txt') response.end('just some notes');
      else if (request.url === '/model.gltf') response.end(JSON.stringify(gltf));
      else if (request.url === '/cube.glb') response.end(noHumanoid);
      else response.writeHead(404).end();
    });
    // One without: the browser withholds its answer from the page.
    corsless = createServer((_request, response) => response.end(noHumanoid));
    await Promise.all([files, corsless].map((server) => new Promise<void>((resolveListen) => server.listen(0, '127.0.0.1', resolveListen))));
    filesOrigin = `http://127.0.0.1:${(files.address() as AddressInfo).port}`;
    corslessOrigin = `http://127.0.0.1:${(corsless.address() as AddressInfo).port}`;
    const log = (): void => undefined;
    const source = (fixture: string) => createReplaySource(join(REPO_ROOT, fixture), { loop: true });
    // The page's Content-Security-Policy lets it reach these servers, so what the test sees is the browser's own refusal.
    const allowConnect = [filesOrigin, corslessOrigin, `http://127.0.0.1:${UNSAFE_PORT}`, `ws://127.0.0.1:${UNSAFE_PORT}`];
    bridge = await startBridge({ port: 0, staticRoot, source: source('tests/fixtures/default.skel.jsonl'), allowConnect, log });
    privacyBridge = await startBridge({ port: 0, staticRoot, source: source('tests/fixtures/privacy-standing.skel.jsonl'), privacy: true, log });
    browser = await launchBrowser();
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await bridge?.close();
    await privacyBridge?.close();
    await Promise.all([files, corsless].map((server) => new Promise((resolveClose) => (server === undefined ? resolveClose(undefined) : server.close(resolveClose)))));
  });

  it('must draw the overlay’s bone lines on the mirrored avatar', async () => {
    const app = await openApp(browser.context, bridge.url, '/?overlay=1&mirror=1');
    await app.waitForPose();
    const bones = [['leftUpperArm', 'leftLowerArm'], ['rightUpperArm', 'rightLowerArm'], ['spine', 'chest'], ['leftUpperLeg', 'leftLowerLeg']] as const;
    // The bones' lines are where the mirrored skeleton puts them (joints() mirrors like the avatar).
    await waitForValue(async () => (await boneMidpointPixels(app, bones)).map(classify), (classes) => classes.every((c) => c !== null), 15_000, 'overlay lines on every sampled bone with mirror on');
    // And there is the avatar, not the background: with the overlay off the same points show its body.
    await app.page.keyboard.press('o');
    await waitForValue(
      async () => {
        const [background] = await app.pixels([[4, 4]]);
        return (await boneMidpointPixels(app, bones.slice(2))).map((pixel) => colourDistance(pixel, background));
      },
      (distances) => distances.every((d) => d > 30),
      10_000,
      'avatar pixels under the mirrored overlay',
    );
    const joints = await app.joints();
    expect(joints.leftUpperArm![0]).toBeLessThan(joints.rightUpperArm![0]);
    expect(app.problems.pageErrors).toEqual([]);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must colour the withheld bones as not sent and name them in the legend in privacy mode only', async () => {
    const plain = await openApp(browser.context, bridge.url, '/?overlay=1');
    await plain.waitForPose();
    await waitForVisibility(plain.page, '#legend', true);
    await waitForVisibility(plain.page, '#legend-withheld', false);
    await plain.page.close();

    const app = await openApp(browser.context, privacyBridge.url, '/?overlay=1');
    await app.waitForPose();
    await waitForVisibility(app.page, '#legend-withheld', true, 10_000);
    await waitForText(app.page, '#legend-withheld', /^not sent: privacy$/);
    const legs = [['leftUpperLeg', 'leftLowerLeg'], ['rightUpperLeg', 'rightLowerLeg']] as const;
    await waitForValue(async () => (await boneMidpointPixels(app, legs)).map(classify), (classes) => classes.every((c) => c === 'withheld'), 15_000, 'leg lines in the not-sent colour');
    expect(app.problems.pageErrors).toEqual([]);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must say that an avatar server without CORS headers may be the cause', async () => {
    const url = `${corslessOrigin}/me.glb`;
    const app = await openApp(browser.context, bridge.url, `/?avatar=${encodeURIComponent(url)}`);
    const message = await waitForMessage(app, 'avatar');
    expect(message.detail).toBe(
      `Could not download the avatar from ${url} (Failed to fetch). Either that server cannot be reached, or it does not allow this page to load the file: ` +
        'a file on another server must be sent with CORS headers (Access-Control-Allow-Origin) for the page to read it. Check the address, ask for CORS on that server, or download the file and drop it on the page. Showing the default avatar instead.',
    );
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must name a file of another type without its folders', async () => {
    const app = await openApp(browser.context, bridge.url, `/?avatar=${encodeURIComponent(`${filesOrigin}/notes.txt`)}`);
    const message = await waitForMessage(app, 'avatar');
    expect(message.title).toBe('Could not use the avatar "notes.txt"');
    expect(message.detail).toBe('"notes.txt" is a .txt file, which is not supported. Use a .vrm, .glb or .gltf (glTF 2.0) file. Showing the default avatar instead.');
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must say which buffer a .gltf lacks, in one sentence', async () => {
    const app = await openApp(browser.context, bridge.url, `/?avatar=${encodeURIComponent(`${filesOrigin}/model.gltf`)}`);
    const message = await waitForMessage(app, 'avatar');
    expect(message.detail).toBe('Could not load the file "model-missing.bin" that "model.gltf" keeps its mesh data in. Put it next to "model.gltf" (same folder, same name), or export the model as .glb, which holds everything in one file. Showing the default avatar instead.');
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must name the missing body parts of a model that is no humanoid in words', async () => {
    const app = await openApp(browser.context, bridge.url, `/?avatar=${encodeURIComponent(`${filesOrigin}/cube.glb`)}`);
    const message = await waitForMessage(app, 'avatar');
    expect(message.detail).toMatch(/so no body part it needs was found \(hips, spine, head, arms and legs\)/);
    expect(message.detail).not.toMatch(/leftUpperArm|rightLowerLeg/);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must say that the browser refuses the bridge’s port instead of asking whether it runs', async () => {
    const app = await openApp(browser.context, bridge.url, `/?server=ws://127.0.0.1:${UNSAFE_PORT}/ws`);
    const message = await waitForMessage(app, 'connection');
    expect(message).toMatchObject({ kind: 'error', title: 'The browser will not connect to the bridge' });
    expect(message.detail).toBe(
      "The browser refuses to connect to port 1, whatever runs there: it is on the browsers' list of unsafe ports (Chrome says ERR_UNSAFE_PORT). Start the bridge on another port (npm start -- --port 8080) and use that port in server=.",
    );
    await waitForText(app.page, '.message[data-kind="error"]', /unsafe ports/);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must say that ?privacy=1 switched the room, and tell a page opened later who did not switch it', async () => {
    const first = await openApp(browser.context, bridge.url, '/?privacy=1');
    await first.waitForPose();
    const said = await waitForMessage(first, 'privacy');
    expect(said).toMatchObject({ kind: 'info', title: 'Privacy is on for the whole room' });
    expect(said.detail).toMatch(/stays on after this page closes: pages opened later, also without \?privacy=1/);
    await waitForText(first.page, '#privacy-text', /^Privacy: only head and arms leave the sensor’s computer$/);
    await first.page.close();

    const later = await openApp(browser.context, bridge.url, '/');
    await later.waitForPose();
    await waitForText(later.page, '#privacy-text', /^Privacy: on for this room \(switched on by a page or the bridge; press P to switch it off\)$/, 10_000);
    expect(await later.page.getAttribute('#privacy-indicator', 'title')).toMatch(/until Privacy is pressed again on the sensor’s computer or the bridge restarts/);
    await later.page.keyboard.press('p');
    await waitForText(later.page, '#privacy-text', /^Full body is streamed$/, 10_000);
    expect(later.problems.pageErrors).toEqual([]);
    await later.page.close();
  }, E2E_TEST_TIMEOUT_MS);
});
