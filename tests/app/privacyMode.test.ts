import { describe, expect, it } from 'vitest';
import { type AppState, AppStore } from '../../src/client/appState';
import type { UserMessage } from '../../src/app/messageArea';
import { PrivacyMode } from '../../src/app/privacyMode';
import { describePrivacy, type PrivacyStatus } from '../../src/app/privacyStatus';
import type { RecordedJoint } from '../../src/recording/recordingTypes';
import type { SynthesisConfig } from '../../src/synthesis/synthesisConfig';

const INITIAL: AppState = { ui: true, overlay: false, stats: false, mirror: false, framing: 'full', privacy: false, background: { kind: 'room' } };

/** A privacy mode whose bridge accepts config while `connected` and `allowed`. */
function setup(privacy = false) {
  const store = new AppStore({ ...INITIAL, privacy });
  const link = { connected: false, allowed: true };
  const sent: boolean[] = [];
  const worker: Partial<SynthesisConfig>[] = [];
  const statuses: PrivacyStatus[] = [];
  const reports: UserMessage[] = [];
  const mode = new PrivacyMode(store, {
    sendToBridge: (on) => {
      if (!link.connected || !link.allowed) return false;
      sent.push(on);
      return true;
    },
    configureWorker: (config) => worker.push(config),
    showStatus: (status) => statuses.push(status),
    report: (message) => reports.push(message),
  });
  const level = (): string | undefined => statuses.at(-1)?.level;
  return { store, mode, link, sent, worker, statuses, reports, level };
}

function user() {
  const joint: NonNullable<RecordedJoint> = [1, 2, 3, 1, 0, 0, 0, 1, 1];
  return { id: 1, state: 'tracked' as const, joints: Array.from({ length: 15 }, (): RecordedJoint => [...joint]) };
}

describe('describePrivacy', () => {
  it('must say what leaves the sensor computer in each case', () => {
    expect(describePrivacy(true, false)).toMatchObject({ level: 'private', title: expect.stringMatching(/only head and arms/) });
    expect(describePrivacy(true, true).level).toBe('private');
    expect(describePrivacy(false, false)).toMatchObject({ level: 'full', title: 'Full body is streamed' });
    expect(describePrivacy(false, true)).toMatchObject({ level: 'local-only', detail: expect.stringMatching(/--privacy/) });
    expect(describePrivacy(null, true)).toMatchObject({ level: 'unknown', title: expect.stringMatching(/requested/) });
  });
});

describe('PrivacyMode', () => {
  it('must show the status at once and configure the worker with the effective privacy', () => {
    const { mode, worker, level } = setup(true);
    expect(level()).toBe('unknown');
    expect(worker).toEqual([{ privacy: true }]);
    expect(mode.effective).toBe(true);
  });

  it('must send a request made before connecting once the bridge says hello', () => {
    const { mode, link, sent, level } = setup(true);
    link.connected = true;
    mode.bridgeHello(false);
    expect(sent).toEqual([true]);
    mode.bridgeConfig(true);
    expect(level()).toBe('private');
  });

  it('must switch the bridge where it allows: on, then off, following its answers', () => {
    const { store, mode, link, sent, worker, level, reports } = setup(false);
    link.connected = true;
    mode.bridgeHello(false);
    expect(level()).toBe('full');
    store.toggle('privacy');
    expect(sent).toEqual([true]);
    mode.bridgeConfig(true);
    expect(level()).toBe('private');
    store.toggle('privacy');
    expect(sent).toEqual([true, false]);
    mode.bridgeConfig(false);
    expect(level()).toBe('full');
    expect(store.state.privacy).toBe(false);
    expect(worker).toEqual([{ privacy: false }, { privacy: true }, { privacy: false }]);
    expect(reports).toEqual([]);
  });

  it('must follow the room when another page switches it, and never send that back', () => {
    const { store, mode, link, sent, reports } = setup(false);
    link.connected = true;
    mode.bridgeHello(true);
    expect(store.state.privacy).toBe(true);
    mode.bridgeConfig(false);
    expect(store.state.privacy).toBe(false);
    expect(sent).toEqual([]);
    expect(reports.map((r) => r.title)).toEqual(['Privacy was switched off for this room']);
  });

  it('must say that privacy stays on when the bridge forces it', () => {
    const { store, mode, link, sent, reports, level, statuses } = setup(false);
    link.connected = true;
    mode.bridgeHello(true);
    store.toggle('privacy');
    expect(sent).toEqual([false]);
    mode.bridgeConfig(true);
    expect(store.state.privacy).toBe(true);
    expect(level()).toBe('private');
    expect(reports[0]).toMatchObject({ title: 'Privacy stays on', detail: expect.stringMatching(/--privacy/) });
    // The page now knows who holds it: no longer "switched on by a page or the bridge".
    expect(statuses.at(-1)!.title).toBe('Privacy: only head and arms leave the sensor’s computer');
  });

  it('must work on this page only after a refusal, and say that the full body is still streamed', () => {
    const { store, mode, link, sent, worker, level, reports } = setup(false);
    link.connected = true;
    mode.bridgeHello(false);
    store.toggle('privacy');
    expect(sent).toEqual([true]);
    link.allowed = false;
    mode.bridgeRefused();
    expect(level()).toBe('local-only');
    expect(worker.at(-1)).toEqual({ privacy: true });
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ kind: 'warning', title: 'The bridge still streams the full body', detail: expect.stringMatching(/sensor’s own computer/) });
    const prepared = mode.prepareUser(user())!;
    expect(prepared.joints.map((joint) => joint !== null)).toEqual([true, true, true, true, true, true, true, true, false, false, false, false, false, false, false]);
    store.toggle('privacy');
    expect(mode.prepareUser(user())!.joints.every((joint) => joint !== null)).toBe(true);
    store.toggle('privacy');
    expect(reports).toHaveLength(2);
    // A new connection may try again.
    link.allowed = true;
    mode.bridgeHello(false);
    expect(sent).toEqual([true, true]);
  });

  it('must not send config where the hello says this page may not change privacy, and work on this page only', () => {
    const { store, mode, link, sent, worker, level, reports } = setup(true);
    link.connected = true;
    mode.bridgeHello(false, false);
    expect(sent).toEqual([]);
    expect(level()).toBe('local-only');
    expect(worker.at(-1)).toEqual({ privacy: true });
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ kind: 'warning', title: 'The bridge still streams the full body' });
    expect(mode.prepareUser(user())!.joints.slice(8).every((joint) => joint === null)).toBe(true);
    store.toggle('privacy');
    store.toggle('privacy');
    expect(sent).toEqual([]);
    // Where the hello allows it, the request goes to the bridge.
    mode.bridgeHello(false, true);
    expect(sent).toEqual([true]);
  });

  it('must leave frames alone while the bridge applies privacy itself, or nobody asked', () => {
    const { store, mode, link } = setup(false);
    expect(mode.prepareUser(user())!.joints.every((joint) => joint !== null)).toBe(true);
    link.connected = true;
    mode.bridgeHello(true);
    expect(store.state.privacy).toBe(true);
    expect(mode.prepareUser(user())!.joints.every((joint) => joint !== null)).toBe(true);
    expect(mode.prepareUser(null)).toBeNull();
  });

  it('must forget the bridge on disconnect and re-send privacy to a worker that became ready', () => {
    const { mode, link, worker, level } = setup(true);
    link.connected = true;
    mode.bridgeHello(true);
    mode.disconnected();
    expect(mode.bridge).toBeNull();
    expect(level()).toBe('unknown');
    mode.workerReady();
    expect(worker).toEqual([{ privacy: true }, { privacy: true }]);
  });

  it('must tell a page that only follows the room’s privacy that another switched it, and how it ends', () => {
    const { store, mode, link, statuses } = setup(false);
    link.connected = true;
    mode.bridgeHello(true, true);
    expect(store.state.privacy).toBe(true);
    expect(statuses.at(-1)).toMatchObject({
      level: 'private',
      title: 'Privacy: on for this room (switched on by a page or the bridge; press P to switch it off)',
      detail: expect.stringMatching(/This page did not switch it on: a page on the sensor’s computer did \(one opened with \?privacy=1 does\).*until Privacy is pressed again on the sensor’s computer or the bridge restarts/),
    });
    // A page that may not switch it is not told to press P.
    const remote = setup(false);
    remote.link.connected = true;
    remote.mode.bridgeHello(true, false);
    expect(remote.statuses.at(-1)!.title).toBe('Privacy: on for this room (switched on at the sensor’s computer)');
  });

  it('must say that ?privacy=1 switched the whole room, for pages opened later too', () => {
    const { mode, link, reports, statuses } = setup(true);
    link.connected = true;
    mode.bridgeHello(false, true);
    mode.bridgeConfig(true);
    expect(reports).toEqual([expect.objectContaining({ kind: 'info', title: 'Privacy is on for the whole room', detail: expect.stringMatching(/stays on after this page closes: pages opened later, also without \?privacy=1/) })]);
    expect(statuses.at(-1)).toMatchObject({ title: 'Privacy: only head and arms leave the sensor’s computer', detail: expect.stringMatching(/also pages opened later and after this one closes/) });
  });

  it('must count the switch as this page’s own once the person presses P', () => {
    const { store, mode, link, statuses } = setup(false);
    link.connected = true;
    mode.bridgeHello(true, true);
    store.toggle('privacy');
    mode.bridgeConfig(false);
    store.toggle('privacy');
    mode.bridgeConfig(true);
    expect(statuses.at(-1)!.title).toBe('Privacy: only head and arms leave the sensor’s computer');
  });
});
