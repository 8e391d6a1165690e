import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { DebugPerson, HotenDebugHook } from '../../src/app/debugHook';
import { type AppPage, openApp } from './appPage';
import { waitForValue } from './browser';
import { SCREENSHOT_FOLDER } from './screenshotFolder';
import { colourDistance, E2E_TEST_TIMEOUT_MS, type E2eSession, startSession } from './e2eSession';

/**
 * Two people in front of the sensor (tests/fixtures/two-people.skel.jsonl, simulated with
 * --people 2): each gets an avatar of their own, side by side, and ?user=nearest shows one.
 */

type HookWindow = Window & { __hoten: HotenDebugHook };

const people = (app: AppPage): Promise<DebugPerson[]> => app.page.evaluate(() => (window as unknown as HookWindow).__hoten.people());

describe('several people (browser)', () => {
  let session: E2eSession;

  beforeAll(async () => {
    session = await startSession('tests/fixtures/two-people.skel.jsonl');
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('must give each of two people an avatar of their own, one in each half of the view, both drawn', async () => {
    const app = await openApp(session.browser.context, session.baseUrl, '/');
    await app.waitForPose();
    const shown = await waitForValue(() => people(app), (list) => list.length === 2 && list.every((p) => p.opacity === 1), 30_000, 'two avatars fully shown');
    expect(new Set(shown.map((p) => p.userId)).size).toBe(2);
    expect(shown.map((p) => p.slot).sort()).toEqual([0, 1]);
    const width = await app.page.evaluate(() => document.getElementById('view')!.clientWidth);
    const hipsX = shown.map((p) => p.joints.hips![0]).sort((a, b) => a - b);
    expect(hipsX[0]).toBeLessThan(width / 2);
    expect(hipsX[1]).toBeGreaterThan(width / 2);
    // Pixels on each body differ from the background (polled: the copy's shaders may still compile).
    await waitForValue(
      async () => {
        const list = await people(app);
        const points: [number, number][] = [[4, 4]];
        for (const person of list) points.push(person.joints.chest!, person.joints.hips!);
        const [background, ...onBodies] = await app.pixels(points);
        return list.length === 2 ? onBodies.map((pixel) => colourDistance(pixel, background)) : [];
      },
      (distances) => distances.length === 4 && distances.every((distance) => distance > 30),
      20_000,
      'pixels on both bodies that differ from the background',
    );
    // Everyone, hands included, is inside the view.
    const height = await app.page.evaluate(() => document.getElementById('view')!.clientHeight);
    for (const person of await people(app)) {
      for (const joint of ['head', 'leftHand', 'rightHand', 'leftFoot', 'rightFoot'] as const) {
        const [x, y] = person.joints[joint]!;
        expect(x, `${joint} of user ${person.userId}`).toBeGreaterThan(0);
        expect(x).toBeLessThan(width);
        expect(y).toBeGreaterThan(0);
        expect(y).toBeLessThan(height);
      }
    }
    await app.page.keyboard.press('s');
    await app.page.keyboard.press('o');
    // A clean take: both people have every joint from the sensor (except for a moment when the replay starts over).
    const line = await waitForValue(() => app.page.locator('#stat-people').textContent(), (text) => text !== null && /^2: #\d+ 15\/15 sensed, segment \d+; #\d+ 15\/15 sensed, segment \d+$/.test(text), 15_000, 'the stats line: two people, each with 15 of 15 joints from the sensor');
    expect(line).toBeTruthy();
    await app.page.keyboard.press('s');
    await app.page.waitForTimeout(300);
    await mkdir(SCREENSHOT_FOLDER, { recursive: true });
    await app.page.screenshot({ path: join(SCREENSHOT_FOLDER, 'two-people.png') });
    expect(app.problems.pageErrors).toEqual([]);
    expect(app.problems.consoleErrors).toEqual([]);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);

  it('must show one avatar with ?user=nearest', async () => {
    const app = await openApp(session.browser.context, session.baseUrl, '/?user=nearest');
    await app.waitForPose();
    // Long enough for a second avatar to have faded in if there were one.
    await app.page.waitForTimeout(1500);
    const shown = await people(app);
    expect(shown).toHaveLength(1);
    expect(shown[0].opacity).toBe(1);
    expect(app.problems.pageErrors).toEqual([]);
    await app.page.close();
  }, E2E_TEST_TIMEOUT_MS);
});
