import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { OVERLAY_COLORS, type OverlaySource } from '../../src/app/overlayColors';
import type { HotenDebugHook } from '../../src/app/debugHook';
import { BONE_INDEX, type CanonicalBoneName } from '../../src/skeleton/canonicalSkeleton';
import { PRIVACY_KEEP } from '../../src/skeleton/sensorJoints';
import { SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { buildAppOnce, REPO_ROOT } from './appBuild';
import { SCREENSHOT_FOLDER } from './screenshotFolder';
import { type AppPage, openApp } from './appPage';
import { waitForText, waitForValue } from './browser';
import { colourDistance, E2E_TEST_TIMEOUT_MS, type E2eSession, startSession } from './e2eSession';
import { type PageBridge, startPageBridge } from './pageBridge';

/**
 * Reliability and synthesis seen from the page: the overlay's colours follow the worker's
 * verdicts on the occluded-arm fixture, and in privacy mode the hidden joints never reach the
 * page while the avatar still stands on synthesized legs.
 */

type HookWindow = Window & { __hoten: HotenDebugHook };

/** Overlay class of an sRGB pixel: the nearest overlay colour, or null when none is near. */
function classify(pixel: readonly number[]): OverlaySource | null {
  let best: OverlaySource | null = null;
  let bestDistance = 60;
  for (const source of ['sensor', 'replaced', 'never'] as const) {
    const distance = colourDistance(pixel, OVERLAY_COLORS[source].map((c) => c * 255));
    if (distance < bestDistance) {
      best = source;
      bestDistance = distance;
    }
  }
  return best;
}

interface OverlaySample {
  t: number;
  boneSource: number[];
  jointReliable: number[];
  sensorPresent: boolean[];
  /** Pixel halfway along each forearm, where the overlay draws that bone. */
  forearmPixels: Record<'leftLowerArm' | 'rightLowerArm', number[]>;
}

/** Reads pose, projected joints and pixels in one task, so all three belong to the same frame. */
async function sampleOverlay(app: AppPage): Promise<OverlaySample | null> {
  return app.page.evaluate(() => {
    const hook = (window as unknown as HookWindow).__hoten;
    const pose = hook.pose();
    if (pose === null) return null;
    const joints = hook.joints();
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d')!;
    context.drawImage(canvas, 0, 0);
    const forearmPixels = {} as Record<'leftLowerArm' | 'rightLowerArm', number[]>;
    for (const [bone, end] of [['leftLowerArm', 'leftHand'], ['rightLowerArm', 'rightHand']] as const) {
      const a = joints[bone]!;
      const b = joints[end]!;
      forearmPixels[bone] = Array.from(context.getImageData(Math.round((a[0] + b[0]) / 2), Math.round((a[1] + b[1]) / 2), 1, 1).data);
    }
    return { t: pose.t, boneSource: pose.boneSource, jointReliable: pose.jointReliable, sensorPresent: pose.sensorPresent, forearmPixels };
  });
}

describe('synthesis in the page (browser)', () => {
  let session: E2eSession;
  let privacyBridge: PageBridge | null = null;

  beforeAll(async () => {
    session = await startSession('tests/fixtures/occluded-arm.skel.jsonl');
  }, 120_000);

  afterAll(async () => {
    await privacyBridge?.close();
    await session?.close();
  });

  it('must turn overlay joints and bones from sensor to replaced when the arm is occluded', async () => {
    const app = await openApp(session.browser.context, session.baseUrl, '/?overlay=1');
    await app.waitForPose();
    const seen = { reliableArm: false, replacedArm: false, replacedBone: false, drawnSensor: false, drawnReplaced: false };
    let screenshotTaken = false;
    await waitForValue(
      async () => {
        const sample = await sampleOverlay(app);
        if (sample === null) return seen;
        const armJoints = [4, 5, 6, 7];
        if (armJoints.some((j) => sample.sensorPresent[j] && sample.jointReliable[j] === 1)) seen.reliableArm = true;
        if (armJoints.some((j) => sample.sensorPresent[j] && sample.jointReliable[j] === 0)) seen.replacedArm = true;
        for (const bone of ['leftLowerArm', 'rightLowerArm'] as const) {
          const source = sample.boneSource[BONE_INDEX[bone]];
          const drawn = classify(sample.forearmPixels[bone]);
          if (source === SOURCE_REPLACED) seen.replacedBone = true;
          if (source === SOURCE_SENSOR && drawn === 'sensor') seen.drawnSensor = true;
          if (source === SOURCE_REPLACED && drawn === 'replaced') {
            seen.drawnReplaced = true;
            if (!screenshotTaken) {
              screenshotTaken = true;
              // A pointer movement brings back the control bar, which fades while the pointer rests.
              await app.page.mouse.move(700, 300);
              await app.page.waitForTimeout(500);
              await mkdir(SCREENSHOT_FOLDER, { recursive: true });
              await app.page.screenshot({ path: join(SCREENSHOT_FOLDER, 'overlay.png') });
            }
          }
        }
        return seen;
      },
      (value) => Object.values(value).every(Boolean),
      30_000,
      'the occluded arm going from sensor (green) to replaced (orange) in the pose and on screen',
    );
    await waitForText(app.page, '#legend-segment', /^\d+$/);
    expect(app.problems.pageErrors).toEqual([]);
    expect(app.problems.consoleErrors).toEqual([]);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must switch the room to privacy from a page on the sensor computer, and back', async () => {
    const page = await session.browser.context.newPage();
    const wire = recordWireFrames(page);
    const app = await openApp(session.browser.context, session.baseUrl, '/', page);
    await app.waitForPose();
    await waitForText(page, '#privacy-text', /^Full body is streamed$/);
    await page.keyboard.press('p');
    await waitForText(page, '#privacy-text', /^Privacy: only head and arms leave the sensor’s computer$/);
    expect(await page.getAttribute('#button-privacy', 'aria-pressed')).toBe('true');
    const switchedAt = wire.length;
    await waitForValue(async () => wire.length, (count) => count >= switchedAt + 10, 10_000, '10 frames after the switch');
    // Frames sent after the bridge's config carry no hidden joint.
    for (const joints of wire.slice(switchedAt + 2)) expect(joints.slice(8)).toEqual([null, null, null, null, null, null, null]);
    expect((await app.state()).bridgePrivacy).toBe(true);
    await page.keyboard.press('p');
    await waitForText(page, '#privacy-text', /^Full body is streamed$/);
    const backAt = wire.length;
    await waitForValue(async () => wire.length, (count) => count >= backAt + 5, 10_000, '5 frames after switching back');
    expect(wire.at(-1)!.slice(8).some((joint) => joint !== null)).toBe(true);
    expect(app.problems.consoleErrors).toEqual([]);
    await page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must receive no hidden joints in privacy mode and still draw legs', async () => {
    privacyBridge = await startPageBridge(await buildAppOnce(), 'tests/fixtures/privacy-standing.skel.jsonl', { privacy: true });
    const page = await session.browser.context.newPage();
    const wire = recordWireFrames(page);
    const app = await openApp(session.browser.context, privacyBridge.handle.url, '/?privacy=1', page);
    const pose = await app.waitForPose();
    await waitForValue(async () => wire.length, (count) => count >= 20, 10_000, '20 frames on the socket');
    for (const joints of wire) {
      joints.forEach((joint, index) => {
        if (PRIVACY_KEEP[index] === 0) expect(joint, `joint ${index} must be null on the wire`).toBeNull();
      });
    }
    expect(pose.sensorPresent.slice(8)).toEqual([false, false, false, false, false, false, false]);
    expect(pose.sensorPresent.slice(0, 8)).toContain(true);
    await waitForText(page, '#privacy-text', /^Privacy: only head and arms leave the sensor’s computer$/);
    expect((await app.state()).bridgePrivacy).toBe(true);

    // Legs: rotations present (unit quaternions, not from the sensor), and drawn below the hips.
    const legs: CanonicalBoneName[] = ['leftUpperLeg', 'leftLowerLeg', 'rightUpperLeg', 'rightLowerLeg'];
    const current = (await app.pose())!;
    for (const bone of legs) {
      const b = BONE_INDEX[bone];
      const q = current.rotations.slice(b * 4, b * 4 + 4);
      expect(Math.hypot(...q)).toBeCloseTo(1, 3);
      expect(current.boneSource[b]).not.toBe(SOURCE_SENSOR);
    }
    await waitForValue(
      async () => {
        const joints = await app.joints();
        const points: [number, number][] = [];
        for (const [from, to] of [['leftUpperLeg', 'leftLowerLeg'], ['leftLowerLeg', 'leftFoot'], ['rightUpperLeg', 'rightLowerLeg'], ['rightLowerLeg', 'rightFoot']] as const) {
          const a = joints[from]!;
          const b = joints[to]!;
          if (!(b[1] > joints.hips![1])) return false;
          points.push([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2]);
        }
        const onLegs = await app.pixels(points);
        // The same rows at the left edge show the background.
        const beside = await app.pixels(points.map(([, y]) => [4, y] as [number, number]));
        return onLegs.every((pixel, i) => colourDistance(pixel, beside[i]) > 25);
      },
      Boolean,
      10_000,
      'leg pixels (thighs and shins below the hips) that differ from the background',
    );
    // The bridge runs with --privacy: the page cannot turn it off, and says so.
    await page.keyboard.press('p');
    await waitForText(page, '.message[data-kind="info"]', /Privacy stays on/);
    await waitForText(page, '#privacy-text', /^Privacy: only head and arms/);
    expect(app.problems.pageErrors).toEqual([]);
    expect(app.problems.consoleErrors).toEqual([]);
    await page.close();
  }, E2E_TEST_TIMEOUT_MS);
});

/** Collects the joints of every user of every frame message the page receives on its WebSockets. */
function recordWireFrames(page: Page): unknown[][] {
  const joints: unknown[][] = [];
  page.on('websocket', (socket) => {
    socket.on('framereceived', ({ payload }) => {
      const message = JSON.parse(typeof payload === 'string' ? payload : payload.toString('utf8')) as { type: string; frame?: { users: { joints: unknown[] }[] } };
      if (message.type === 'frame' && message.frame !== undefined) for (const user of message.frame.users) joints.push(user.joints);
    });
  });
  return joints;
}
