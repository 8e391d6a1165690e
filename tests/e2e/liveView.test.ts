import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type AppPage, openApp } from './appPage';
import { waitForText, waitForValue, waitForVisibility } from './browser';
import { colourDistance, E2E_TEST_TIMEOUT_MS, type E2eSession, startSession } from './e2eSession';

/**
 * The live view in a real browser: the bridge replays the default fixture, the page connects,
 * the worker synthesizes, the avatar moves. One browser and one page for the whole file.
 */
describe('live view (browser)', () => {
  let session: E2eSession;
  let app: AppPage;

  beforeAll(async () => {
    session = await startSession('tests/fixtures/default.skel.jsonl');
    app = await openApp(session.browser.context, session.baseUrl, '/');
    await app.waitForPose();
  }, 120_000);

  afterAll(async () => {
    await session?.close();
  });

  it('must load without console errors and go live', async () => {
    const state = await app.state();
    expect(state.connection).toBe('live');
    expect(state.worker).toBe('ready');
    expect(state.avatar).toMatchObject({ status: 'ready', source: 'avatar.glb', kind: 'hoten' });
    expect(state.socketUrl).toBe(session.bridge.handle.socketUrl);
    expect(app.problems.pageErrors).toEqual([]);
    expect(app.problems.consoleErrors).toEqual([]);
    await waitForText(app.page, '#status-text', /^Live/);
  }, E2E_TEST_TIMEOUT_MS);

  it('must draw the avatar: pixels on its body differ from the background', async () => {
    // Polled: the first frames may be drawn before every shader is ready.
    await waitForValue(
      async () => {
        const joints = await app.joints();
        const [background, ...onBody] = await app.pixels([[4, 4], joints.chest!, joints.hips!, joints.head!]);
        return onBody.map((pixel) => colourDistance(pixel, background));
      },
      (distances) => distances.every((distance) => distance > 30),
      10_000,
      'avatar pixels (chest, hips, head) that differ from the background',
    );
  }, E2E_TEST_TIMEOUT_MS);

  it('must move the bones over time with the replay', async () => {
    const first = (await app.pose())!;
    const later = await waitForValue(() => app.pose(), (pose) => pose !== null && pose.t > first.t + 500, 10_000, 'a pose 0.5 s later');
    let largest = 0;
    for (let i = 0; i < first.rotations.length; i++) largest = Math.max(largest, Math.abs(first.rotations[i] - later!.rotations[i]));
    expect(largest).toBeGreaterThan(0.01);
    const stats = await app.stats();
    expect(stats.posesReceived).toBeGreaterThan(10);
    expect(stats.fps).toBeGreaterThan(0);
  }, E2E_TEST_TIMEOUT_MS);

  it('must keep the avatar centred with its feet on the floor', async () => {
    const pose = (await app.pose())!;
    expect(Math.abs(pose.rootPosition[0])).toBeLessThan(0.5);
    expect(Math.abs(pose.rootPosition[2])).toBeLessThan(0.5);
    // Hips about a leg length above the floor (1 m on the canonical skeleton).
    expect(pose.rootPosition[1]).toBeGreaterThan(0.6);
    expect(pose.rootPosition[1]).toBeLessThan(1.3);
  }, E2E_TEST_TIMEOUT_MS);

  it('must keep the hands in the frame and the feet above the control bar over the loop, in full framing', async () => {
    const { height, barTop } = await app.page.evaluate(() => ({
      height: document.getElementById('view')!.clientHeight,
      barTop: document.getElementById('controls')!.getBoundingClientRect().top,
    }));
    let highestWrist = Infinity;
    let lowestFoot = -Infinity;
    for (let sample = 0; sample < 40; sample++) {
      const joints = await app.joints();
      for (const wrist of [joints.leftHand, joints.rightHand]) if (wrist) highestWrist = Math.min(highestWrist, wrist[1]);
      for (const foot of [joints.leftFoot, joints.rightFoot]) if (foot) lowestFoot = Math.max(lowestFoot, foot[1]);
      await app.page.waitForTimeout(125);
    }
    // A hand (about 7 % of the height in view) above the wrist stays inside the canvas.
    expect(highestWrist).toBeGreaterThan(0.07 * height);
    expect(lowestFoot).toBeLessThan(barTop);
  }, E2E_TEST_TIMEOUT_MS);

  it('must show the overlay and the stats with O and S, and the segment id', async () => {
    await app.page.keyboard.press('o');
    await app.page.keyboard.press('s');
    expect((await app.state()).view).toMatchObject({ overlay: true, stats: true });
    await waitForVisibility(app.page, '#legend', true);
    await waitForVisibility(app.page, '#stats', true);
    await waitForText(app.page, '#stat-fps', /^\d+ fps$/);
    await waitForText(app.page, '#stat-worker', /ms$/);
    await waitForText(app.page, '#legend-segment', /^(\d+|–)$/);
    expect(await app.page.getAttribute('#button-overlay', 'aria-pressed')).toBe('true');
    await app.page.keyboard.press('o');
    await app.page.keyboard.press('s');
    await waitForVisibility(app.page, '#legend', false);
    await waitForVisibility(app.page, '#stats', false);
  }, E2E_TEST_TIMEOUT_MS);

  it('must switch framing and mirror from the buttons', async () => {
    const full = await app.joints();
    await app.page.click('#button-framing-upper');
    await waitForValue(async () => (await app.state()).view.framing, (framing) => framing === 'upper', 2000, 'upper framing');
    const upper = await app.joints();
    // Closer in: the head is larger on screen, so head and chest lie further apart.
    expect(Math.abs(upper.head![1] - upper.chest![1])).toBeGreaterThan(1.5 * Math.abs(full.head![1] - full.chest![1]));
    await app.page.click('#button-framing-full');
    const before = await app.joints();
    await app.page.click('#button-mirror');
    expect((await app.state()).view.mirror).toBe(true);
    const mirrored = await app.joints();
    // The shoulders swap sides on screen (facing the camera, the left one is on the right).
    expect(before.leftUpperArm![0]).toBeGreaterThan(before.rightUpperArm![0]);
    expect(mirrored.leftUpperArm![0]).toBeLessThan(mirrored.rightUpperArm![0]);
    await app.page.click('#button-mirror');
  }, E2E_TEST_TIMEOUT_MS);

  it('must hide every control with H and with ?ui=0', async () => {
    await app.page.keyboard.press('h');
    await waitForVisibility(app.page, '#ui', false);
    await app.page.keyboard.press('h');
    await waitForVisibility(app.page, '#ui', true);
    await app.page.click('#button-hide');
    await waitForVisibility(app.page, '#ui', false);
    app = await openApp(session.browser.context, session.baseUrl, '/?ui=0&mirror=1&framing=upper&stats=1', app.page);
    await app.waitForPose();
    await waitForVisibility(app.page, '#ui', false);
    expect((await app.state()).view).toMatchObject({ ui: false, mirror: true, framing: 'upper', stats: true });
  }, E2E_TEST_TIMEOUT_MS);

  it('must have logged no console error while in use', async () => {
    expect(app.problems.pageErrors).toEqual([]);
    expect(app.problems.consoleErrors).toEqual([]);
  }, E2E_TEST_TIMEOUT_MS);

  it('must show the disconnect with a retry countdown when the bridge goes away', async () => {
    await app.page.keyboard.press('h');
    await waitForVisibility(app.page, '#ui', true);
    await session.bridge.close();
    await waitForValue(async () => (await app.state()).connection, (kind) => kind === 'disconnected', 10_000, 'disconnected');
    await waitForText(app.page, '#status-text', /^Disconnected · retrying in \d+ s$/);
    await waitForVisibility(app.page, '#status-retry', true);
  }, E2E_TEST_TIMEOUT_MS);
});
