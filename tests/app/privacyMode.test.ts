import { describe, expect, it } from 'vitest';
import { type AppState, AppStore } from '../../src/client/appState';
import type { UserMessage } from '../../src/app/messageArea';
import { PrivacyMode } from '../../src/app/privacyMode';
import { describePrivacy, type PrivacyStatus } from '../../src/app/privacyStatus';
import type { SynthesisConfig } from '../../src/worker/messages';

const INITIAL: AppState = { ui: true, overlay: false, stats: false, mirror: false, framing: 'full', privacy: false, background: { kind: 'room' } };

function setup(privacy = false, allowed = false) {
  const store = new AppStore({ ...INITIAL, privacy });
  const sent: boolean[] = [];
  const worker: Partial<SynthesisConfig>[] = [];
  const statuses: PrivacyStatus[] = [];
  const reports: UserMessage[] = [];
  const mode = new PrivacyMode(store, {
    sendToBridge: (on) => {
      sent.push(on);
      return allowed;
    },
    configureWorker: (config) => worker.push(config),
    showStatus: (status) => statuses.push(status),
    report: (message) => reports.push(message),
  });
  return { store, mode, sent, worker, statuses, reports };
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
    const { mode, worker, statuses } = setup(true);
    expect(statuses.at(-1)?.level).toBe('unknown');
    expect(worker).toEqual([{ privacy: true }]);
    expect(mode.effective).toBe(true);
  });

  it('must follow the bridge: privacy there means privacy in the worker too', () => {
    const { mode, worker, statuses } = setup(false);
    mode.bridgeSaid(false);
    expect(statuses.at(-1)?.level).toBe('full');
    mode.bridgeSaid(true);
    expect(statuses.at(-1)?.level).toBe('private');
    expect(worker).toEqual([{ privacy: false }, { privacy: true }]);
    mode.bridgeSaid(null);
    expect(worker.at(-1)).toEqual({ privacy: false });
  });

  it('must ask the bridge, and when a viewer may not, say that the full body is still streamed', () => {
    const { store, mode, sent, worker, statuses, reports } = setup(false, false);
    mode.bridgeSaid(false);
    store.toggle('privacy');
    expect(sent).toEqual([true]);
    expect(worker.at(-1)).toEqual({ privacy: true });
    expect(statuses.at(-1)?.level).toBe('local-only');
    expect(reports).toHaveLength(1);
    expect(reports[0]).toMatchObject({ kind: 'warning', title: 'The bridge still streams the full body' });
    store.toggle('privacy');
    expect(sent).toEqual([true, false]);
    expect(reports).toHaveLength(1);
  });

  it('must not warn when the bridge accepted the request', () => {
    const { store, mode, reports } = setup(false, true);
    mode.bridgeSaid(false);
    store.toggle('privacy');
    expect(reports).toHaveLength(0);
  });

  it('must drop the hidden joints before the worker when privacy is on here but not on the bridge', () => {
    const { store, mode } = setup(false);
    mode.bridgeSaid(false);
    const joint: [number, number, number, number, number, number, number, number, number] = [1, 2, 3, 1, 0, 0, 0, 1, 1];
    const user = () => ({ id: 1, state: 'tracked' as const, joints: Array.from({ length: 15 }, () => [...joint] as typeof joint) });
    expect(mode.prepareUser(user())?.joints.every((j) => j !== null)).toBe(true);
    store.toggle('privacy');
    const prepared = mode.prepareUser(user())!;
    expect(prepared.joints.map((j) => j !== null)).toEqual([true, true, true, true, true, true, true, true, false, false, false, false, false, false, false]);
    expect(mode.prepareUser(null)).toBeNull();
  });

  it('must send the privacy again to a worker that became ready', () => {
    const { mode, worker } = setup(true);
    mode.workerReady();
    expect(worker).toEqual([{ privacy: true }, { privacy: true }]);
  });
});
