import { describe, expect, it } from 'vitest';
import { TakeRecorder } from '../../src/camera/takeRecorder';
import { parseRecordingText } from '../../src/recording/parseRecordingLine';
import type { RecordedUser } from '../../src/recording/recordingTypes';

const user = (x: number): RecordedUser => ({ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, (_, j) => (j >= 8 ? null : [x + j, 1000, 1500, 1, 0, 0, 0, 1, 0])) });

describe('TakeRecorder', () => {
  it('must write a valid skeleton-recording v1 take, times from 0, the frames as they were sent', () => {
    const recorder = new TakeRecorder('camera (MediaPipe Pose, model 0)');
    recorder.add({ t: 5000, frame: 17, users: [user(0)] });
    recorder.add({ t: 5500.4, frame: 18, users: [] });
    recorder.add({ t: 6000, frame: 19, users: [user(10)] });
    const { header, frames } = parseRecordingText(recorder.text(), 'take.skel.jsonl');
    expect(header.source).toBe('camera (MediaPipe Pose, model 0)');
    expect(header.fps).toBe(2);
    expect(frames.map((f) => [f.t, f.frame, f.users.length])).toEqual([[0, 0, 1], [500.4, 1, 0], [1000, 2, 1]]);
    // Privacy was applied before: the null joints stay null.
    expect(frames[2].users[0].joints[8]).toBeNull();
    expect(frames[2].users[0].joints[0]![0]).toBe(10);
    expect(recorder.frames).toBe(3);
  });
});
