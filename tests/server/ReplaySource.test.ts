import { afterAll, describe, expect, it } from 'vitest';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { createReplaySource } from '../../server/sources/ReplaySource';
import type { SourceError } from '../../server/sources/SkeletonSource';
import { createTempDir, frameLine, HEADER_LINE } from '../recording/testFiles';
import { until } from './bridgeTestKit';

const temp = createTempDir('replay');
afterAll(() => temp.cleanup());

function collect() {
  const frames: { frame: RecordedFrame; at: number }[] = [];
  const errors: SourceError[] = [];
  let ended = 0;
  return {
    frames,
    errors,
    get ended() {
      return ended;
    },
    events: {
      onFrame: (frame: RecordedFrame) => frames.push({ frame, at: performance.now() }),
      onError: (error: SourceError) => errors.push(error),
      onEnd: () => ended++,
    },
  };
}

describe('ReplaySource', () => {
  it('must play frames at their recorded times and end when not looping', async () => {
    const file = temp.write('timed.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(100, 1), frameLine(200, 2)].join('\n'));
    const source = createReplaySource(file, { loop: false });
    const sink = collect();
    const started = performance.now();
    await source.start(sink.events);
    await until(() => sink.ended === 1, 2000, 'end');
    expect(sink.frames.map(({ frame }) => frame.t)).toEqual([0, 100, 200]);
    const offsets = sink.frames.map(({ at }) => at - started);
    expect(offsets[1]).toBeGreaterThanOrEqual(95);
    expect(offsets[2]).toBeGreaterThanOrEqual(195);
    expect(offsets[2]).toBeLessThan(1000);
    expect(source.header.source).toBe('test');
    await source.stop();
  });

  it('must keep playing when its consumer throws on a frame, and report each throw', async () => {
    const file = temp.write('throwing.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(20, 1), frameLine(40, 2)].join('\n'));
    const source = createReplaySource(file, { loop: false });
    const sink = collect();
    await source.start({
      ...sink.events,
      onFrame: (frame) => {
        sink.events.onFrame(frame);
        if (frame.frame === 1) throw new Error('viewer bug');
      },
    });
    await until(() => sink.ended === 1, 2000, 'end');
    expect(sink.frames.map(({ frame }) => frame.frame)).toEqual([0, 1, 2]);
    expect(sink.errors).toEqual([expect.objectContaining({ code: 'SOURCE_FAILED', message: 'onFrame threw on frame 1: viewer bug' })]);
    await source.stop();
  });

  it('must loop with t and frame continuing across loops', async () => {
    const source = createReplaySource('tests/fixtures/tiny/tiny.skel.jsonl');
    const sink = collect();
    await source.start(sink.events);
    await until(() => sink.frames.length >= 12, 3000, '12 frames');
    await source.stop();
    const count = sink.frames.length;
    const ts = sink.frames.map(({ frame }) => frame.t);
    for (let i = 1; i < ts.length; i++) expect(ts[i]).toBeGreaterThan(ts[i - 1]);
    expect(sink.frames.map(({ frame }) => frame.frame)).toEqual([...Array(count).keys()]);
    // The second loop starts one frame interval (1000/30 ms) after the last frame of the first.
    expect(ts[5]).toBeCloseTo(133.333 + 1000 / 30, 3);
    expect(sink.ended).toBe(0);
    await new Promise((resolve) => setTimeout(resolve, 100));
    expect(sink.frames.length).toBe(count);
  });

  it('must reject start with SOURCE_INVALID naming file:line:field', async () => {
    const badJoint = JSON.stringify({ t: 50, frame: 2, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, (_, j) => (j === 4 ? [1] : null)) }] });
    const file = temp.write('bad.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(33, 1), badJoint].join('\n'));
    const source = createReplaySource(file);
    const sink = collect();
    await expect(source.start(sink.events)).rejects.toMatchObject({ name: 'SourceError', code: 'SOURCE_INVALID', message: `${file}:4: users[0].joints[4]: expected 9 numbers or null` });
    expect(sink.frames).toHaveLength(0);
  });

  it('must reject a file with a line over 1 MiB with SOURCE_INVALID naming the line', async () => {
    const file = temp.write('long-line.skel.jsonl', [HEADER_LINE, frameLine(0, 0), 'x'.repeat(1024 * 1024 + 1), frameLine(66, 2)].join('\n'));
    await expect(createReplaySource(file).start(collect().events)).rejects.toMatchObject({ code: 'SOURCE_INVALID', message: `${file}:3: line is longer than 1048576 bytes; every line must be one frame, and a frame is a few kilobytes` });
  });

  it('must reject a header without frames, and a missing file with SOURCE_NOT_FOUND', async () => {
    const empty = temp.write('empty.skel.jsonl', HEADER_LINE + '\n');
    await expect(createReplaySource(empty).start(collect().events)).rejects.toMatchObject({ code: 'SOURCE_INVALID' });
    await expect(createReplaySource(`${temp.dir}/nope.skel.jsonl`).start(collect().events)).rejects.toMatchObject({ code: 'SOURCE_NOT_FOUND' });
  });

  it('must stop promptly, mid-wait, and allow stop twice', async () => {
    const file = temp.write('slow.skel.jsonl', [HEADER_LINE, frameLine(0, 0), frameLine(5000, 1)].join('\n'));
    const source = createReplaySource(file);
    const sink = collect();
    await source.start(sink.events);
    await until(() => sink.frames.length === 1, 1000, 'first frame');
    const before = performance.now();
    await source.stop();
    await source.stop();
    expect(performance.now() - before).toBeLessThan(200);
    expect(sink.ended).toBe(0);
  });
});
