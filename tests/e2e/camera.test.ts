import { copyFileSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { HotenDebugHook } from '../../src/app/debugHook';
import { SENSOR_INDEX } from '../../src/skeleton/sensorJoints';
import { SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { buildAppOnce, REPO_ROOT } from './appBuild';
import { type AppPage, openApp } from './appPage';
import { launchBrowser, type TestBrowser, waitForValue } from './browser';
import { E2E_TEST_TIMEOUT_MS } from './e2eSession';
import { type PageBridge, startPageBridge } from './pageBridge';
import { startBridge } from '../../server/bridge';

/**
 * The camera source in a real browser: the shared clips played as ?source=video through the
 * page's own pose estimator (its files from the app's build, nothing from elsewhere), and a
 * camera that the browser refuses.
 */

type CameraWindow = Window & { __hoten: HotenDebugHook; __hotenCamera: { element: HTMLVideoElement; counters: { processed: number; detected: number } } };

const CLIPS = ['squats-full-body.mp4', 'thumbs-up-upper-body.mp4'];
const LEG_JOINTS = ['leftHip', 'rightHip', 'leftKnee', 'rightKnee', 'leftFoot', 'rightFoot'] as const;

/** Time for the estimator to load (wasm, graph, model) and give its first result on a software renderer. */
const ESTIMATOR_TIMEOUT_MS = 90_000;

describe('camera source (browser)', () => {
  let bridge: PageBridge;
  let browser: TestBrowser;
  let origin: string;

  beforeAll(async () => {
    const root = await buildAppOnce();
    mkdirSync(join(root, 'media'), { recursive: true });
    for (const clip of CLIPS) copyFileSync(join(REPO_ROOT, '../shared/media', clip), join(root, 'media', clip));
    bridge = await startPageBridge(root, 'tests/fixtures/default.skel.jsonl');
    origin = new URL(bridge.handle.url).origin;
    // The publishing test shows another page beside the camera page: Chromium must not suspend the hidden tab's video and timers.
    browser = await launchBrowser(undefined, ['--autoplay-policy=no-user-gesture-required', '--disable-background-media-suspend', '--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows']);
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await bridge?.close();
  });

  /** Opens a clip as the video source, slowed to a quarter so that the estimator (1–2 images a second here) samples it densely. */
  async function openClip(clip: string): Promise<{ app: AppPage; requests: string[] }> {
    const page = await browser.context.newPage();
    const requests: string[] = [];
    page.on('request', (request) => requests.push(request.url()));
    const app = await openApp(browser.context, bridge.handle.url, `/?source=video&url=media/${clip}`, page);
    await waitForValue(() => page.evaluate(() => (window as unknown as CameraWindow).__hotenCamera?.counters.processed ?? 0), (n) => n > 0, ESTIMATOR_TIMEOUT_MS, 'a first result of the pose estimator');
    await page.evaluate(() => {
      const video = (window as unknown as CameraWindow).__hotenCamera.element;
      video.currentTime = 0;
      video.playbackRate = 0.25;
    });
    return { app, requests };
  }

  it('must pose the avatar from a full-body video, finding the person, with every request to the page’s own origin', async () => {
    const { app, requests } = await openClip(CLIPS[0]);
    const pose = await app.waitForPose();
    expect(pose.rotations.every(Number.isFinite)).toBe(true);
    const counters = await waitForValue(() => app.page.evaluate(() => ({ ...(window as unknown as CameraWindow).__hotenCamera.counters })), (c) => c.processed >= 8, 90_000, 'eight estimated images');
    // (bench:camera measures the rate over whole passes: 1.00 on this clip; a few images here.)
    expect(counters.detected / counters.processed).toBeGreaterThanOrEqual(0.8);
    // A full body in view: most joints are taken from the camera.
    const reliable = (await app.pose())!.jointReliable.reduce((sum, r) => sum + r, 0);
    expect(reliable).toBeGreaterThanOrEqual(10);
    expect(await app.page.locator('#status-text').textContent()).toMatch(/^Video · [\d.]+ poses\/s$/);
    expect(requests.length).toBeGreaterThan(5);
    expect(requests.filter((url) => !url.startsWith(origin))).toEqual([]);
    expect(requests.some((url) => url.includes('/mediapipe/pose/') && url.endsWith('.tflite'))).toBe(true);
    expect(app.problems.pageErrors).toEqual([]);
    await app.page.close();
  }, 180_000);

  it('must synthesize the legs of an upper-body video and let the raised hand follow the person above the head', async () => {
    const { app, requests } = await openClip(CLIPS[1]);
    await app.waitForPose();
    // The thumb is raised about 2 s in: play 1.4–3.2 s at a tenth of the speed, so that the
    // estimator (1–2 images a second on this machine, fewer on a busy one) sees it many times.
    await app.page.evaluate(() => {
      const video = (window as unknown as CameraWindow).__hotenCamera.element;
      video.playbackRate = 0.1;
      video.currentTime = 1.4;
    });
    let handAboveHead = 0;
    let legsSynthesized = 0;
    let samples = 0;
    const until = Date.now() + 45_000;
    while (Date.now() < until) {
      const sample = await app.page.evaluate(() => {
        const w = window as unknown as CameraWindow;
        return { time: w.__hotenCamera.element.currentTime, pose: w.__hoten.pose(), joints: w.__hoten.joints() };
      });
      if (sample.time > 3.2) break;
      if (sample.pose !== null && sample.time >= 1.4) {
        samples++;
        const legs = ['leftUpperLeg', 'rightUpperLeg', 'leftLowerLeg', 'rightLowerLeg'] as const;
        if (legs.every((bone) => sample.pose!.boneSource[BONE_INDEX[bone]] !== SOURCE_SENSOR) && LEG_JOINTS.every((joint) => sample.pose!.jointReliable[SENSOR_INDEX[joint]] === 0)) legsSynthesized++;
        // Screen y grows downwards: the hand drawn above the head.
        if (sample.pose.jointReliable[SENSOR_INDEX.rightHand] === 1 && sample.joints.rightHand![1] < sample.joints.head![1]) handAboveHead++;
      }
      await app.page.waitForTimeout(250);
    }
    // The estimator holds the page's thread for most of each second: reads come when it lets go.
    expect(samples).toBeGreaterThan(5);
    expect(legsSynthesized).toBe(samples);
    expect(handAboveHead).toBeGreaterThan(0);
    expect(requests.filter((url) => !url.startsWith(origin))).toEqual([]);
    expect(app.problems.pageErrors).toEqual([]);
    await app.page.close();
  }, 180_000);

  it('must say so when the camera is refused', async () => {
    // No permission is granted to the page: Chromium refuses getUserMedia without asking.
    const app = await openApp(browser.context, bridge.handle.url, '/?source=camera');
    const message = await waitForValue(() => app.page.evaluate(() => (window as unknown as CameraWindow).__hoten.messages().find((m) => m.key === 'camera') ?? null), (m) => m !== null, 20_000, 'the camera message');
    expect(message!.title).toBe('The camera source could not start');
    expect(message!.detail).toMatch(/^(The camera was refused\. Allow it for this page|No camera was found\.)/);
    expect(await app.page.locator('#status-text').textContent()).toBe('Camera source stopped');
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must publish the video page\'s frames to a room with no source, so that another page shows the same avatar', async () => {
    const root = await buildAppOnce();
    const log: string[] = [];
    const sourceless = await startBridge({ port: 0, staticRoot: root, log: (line) => log.push(line) });
    let closeViewer = async (): Promise<void> => undefined;
    try {
      const page = await browser.context.newPage();
      const publisher = await openApp(browser.context, sourceless.url, `/?source=video&url=media/${CLIPS[0]}&publish=1`, page);
      await waitForValue(() => publisher.page.locator('#status-text').textContent(), (text) => text !== null && text.includes('sent to room default'), ESTIMATOR_TIMEOUT_MS, 'the camera page publishing');
      // The viewer in a browser of its own, as OBS on another machine would be.
      const viewerBrowser = await launchBrowser();
      closeViewer = () => viewerBrowser.close();
      const viewer = await openApp(viewerBrowser.context, sourceless.url, '/');
      await viewer.waitForPose();
      // The viewer's own pipeline warms up on the published frames (1–2 a second): most joints are then taken from them.
      await waitForValue(() => viewer.pose(), (pose) => pose !== null && pose.jointReliable.reduce((sum, r) => sum + r, 0) >= 8, 60_000, 'a viewer pose with most joints from the published frames');
      // The publisher announces its slow rate: its pauses are not "no frames".
      expect((await viewer.state()).connection).toBe('live');
      const stats = sourceless.stats();
      expect(stats.publishers).toBe(1);
      expect(stats.framesFromPublishers).toBeGreaterThan(0);
      await publisher.page.close();
    } finally {
      await closeViewer();
      await sourceless.close();
    }
  }, 180_000);
});
