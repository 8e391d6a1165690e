import { describe, expect, it } from 'vitest';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import { PRIVACY_KEEP } from '../../src/skeleton/sensorJoints';
import { applyPrivacy, isPrivacySafe } from '../../server/privacy';

describe('applyPrivacy', () => {
  it('must null every joint outside PRIVACY_JOINTS and drop truth, for every user', async () => {
    const { frames } = await readRecordingFile('tests/fixtures/tiny/two-users-truth.skel.jsonl');
    for (const frame of frames) {
      const filtered = applyPrivacy(frame);
      expect(isPrivacySafe(filtered)).toBe(true);
      expect(filtered.users).toHaveLength(frame.users.length);
      filtered.users.forEach((user, u) => {
        expect(user.truth).toBeUndefined();
        expect('truth' in user).toBe(false);
        expect(user.id).toBe(frame.users[u].id);
        expect(user.state).toBe(frame.users[u].state);
        user.joints.forEach((joint, j) => {
          if (PRIVACY_KEEP[j] === 1) expect(joint).toEqual(frame.users[u].joints[j]);
          else expect(joint).toBeNull();
        });
      });
      expect(filtered.t).toBe(frame.t);
      expect(filtered.frame).toBe(frame.frame);
    }
  });

  it('must not modify its input', async () => {
    const { frames } = await readRecordingFile('tests/fixtures/tiny/two-users-truth.skel.jsonl');
    const before = JSON.stringify(frames);
    const filtered = frames.map(applyPrivacy);
    expect(JSON.stringify(frames)).toBe(before);
    expect(frames[0].users[0].truth).toBeDefined();
    // The kept joints are copies: changing the output cannot reach the input.
    filtered[0].users[0].joints[0]![0] = 12345;
    expect(frames[0].users[0].joints[0]![0]).not.toBe(12345);
  });

  it('must keep hidden joints hidden when applied twice', async () => {
    const { frames } = await readRecordingFile('tests/fixtures/tiny/tiny.skel.jsonl');
    expect(applyPrivacy(applyPrivacy(frames[0]))).toEqual(applyPrivacy(frames[0]));
  });
});
