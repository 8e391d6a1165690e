import { afterAll, describe, expect, it } from 'vitest';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import { startBridge } from '../../server/bridge';
import { createReplaySource } from '../../server/sources/ReplaySource';
import { createTempDir } from '../recording/testFiles';
import { connectClient, createManualSource, createMemoryLog, makeFrame, until } from './bridgeTestKit';

const temp = createTempDir('record');
afterAll(() => temp.cleanup());

describe('bridge --record', () => {
  it('must record the privacy-filtered frames, without truth, as a valid recording', async () => {
    const file = `${temp.dir}/privacy.skel.jsonl`;
    let ended = false;
    const source = createReplaySource('tests/fixtures/tiny/two-users-truth.skel.jsonl', { loop: false });
    const bridge = await startBridge({ port: 0, source, privacy: true, recordPath: file, log: createMemoryLog().log, onSourceEnd: () => (ended = true) });
    await until(() => ended, 3000, 'end of replay');
    await bridge.close();
    const recorded = await readRecordingFile(file);
    expect(recorded.header.extra).toMatchObject({ privacy: true, clip: 'hand-made' });
    expect(recorded.header.source).toBe('hand-made fixture: two users with truth');
    expect(recorded.frames).toHaveLength(3);
    for (const frame of recorded.frames) {
      expect(frame.users).toHaveLength(2);
      for (const user of frame.users) {
        expect(user.truth).toBeUndefined();
        expect(user.joints.slice(8)).toEqual(Array(7).fill(null));
      }
    }
    expect(recorded.frames[0].users[0].joints[0]).toEqual([0, 1600, 2000, 1, 0, 0, 0, 1, 1]);
  });

  it('must rebase t and frame to the first recorded frame and keep truth without privacy', async () => {
    const file = `${temp.dir}/plain.skel.jsonl`;
    const source = createManualSource();
    const bridge = await startBridge({ port: 0, source, recordPath: file, log: createMemoryLog().log });
    const viewer = await connectClient(bridge.socketUrl);
    const first = makeFrame(5000, 150);
    first.users[0].truth = { positions: Array.from({ length: 15 }, () => [1, 2, 3]), corrupt: [] };
    source.emit(first);
    source.emit(makeFrame(5033.3, 151));
    source.emit(makeFrame(4000, 152));
    await until(() => viewer.messages.filter((m) => m.type === 'frame').length === 3);
    await bridge.close();
    const recorded = await readRecordingFile(file);
    expect(recorded.frames.map((frame) => [frame.t, frame.frame])).toEqual([
      [0, 0],
      [33.3, 1],
    ]);
    expect(recorded.frames[0].users[0].truth).toBeDefined();
  });
});
