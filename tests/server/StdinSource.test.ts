import { spawn } from 'node:child_process';
import { PassThrough } from 'node:stream';
import { describe, expect, it } from 'vitest';
import type { RecordedFrame } from '../../src/recording/recordingTypes';
import { createStdinSource } from '../../server/sources/StdinSource';
import type { SourceError } from '../../server/sources/SkeletonSource';
import { frameLine, HEADER_LINE } from '../recording/testFiles';
import { until } from './bridgeTestKit';

function collect() {
  const frames: RecordedFrame[] = [];
  const errors: SourceError[] = [];
  let ended = 0;
  return {
    frames,
    errors,
    get ended() {
      return ended;
    },
    events: { onFrame: (frame: RecordedFrame) => frames.push(frame), onError: (error: SourceError) => errors.push(error), onEnd: () => ended++ },
  };
}

describe('StdinSource', () => {
  it('must read a header, then frames, even split across chunks', async () => {
    const input = new PassThrough();
    const source = createStdinSource({ input });
    const sink = collect();
    await source.start(sink.events);
    const text = [HEADER_LINE, frameLine(0, 0), frameLine(33, 1)].join('\n') + '\n';
    for (let i = 0; i < text.length; i += 7) input.write(text.slice(i, i + 7));
    input.end();
    await until(() => sink.ended === 1);
    expect(sink.frames.map((frame) => frame.frame)).toEqual([0, 1]);
    expect(source.header.source).toBe('test');
    expect(sink.errors).toEqual([]);
  });

  it('must not let its consumer\'s exception escape into the stream, and keep reading', async () => {
    const input = new PassThrough();
    const sink = collect();
    await createStdinSource({ input }).start({
      ...sink.events,
      onFrame: (frame) => {
        sink.events.onFrame(frame);
        if (frame.frame === 0) throw new Error('viewer bug');
      },
    });
    input.end(frameLine(0, 0) + '\n' + frameLine(1, 1) + '\n');
    await until(() => sink.ended === 1);
    expect(sink.frames.map((frame) => frame.frame)).toEqual([0, 1]);
    expect(sink.errors).toEqual([expect.objectContaining({ code: 'SOURCE_FAILED', message: 'onFrame threw on frame 0: viewer bug' })]);
  });

  it('must accept a frame as the first line', async () => {
    const input = new PassThrough();
    const sink = collect();
    await createStdinSource({ input }).start(sink.events);
    input.end(frameLine(0, 0) + '\n' + frameLine(1, 1));
    await until(() => sink.ended === 1);
    expect(sink.frames).toHaveLength(2);
  });

  it('must report bad lines with their line number, skip them and keep going', async () => {
    const input = new PassThrough();
    const sink = collect();
    await createStdinSource({ input, maxLineBytes: 4096 }).start(sink.events);
    const badJoint = JSON.stringify({ t: 50, frame: 2, users: [{ id: 1, state: 'tracked', joints: Array.from({ length: 15 }, () => [1, 2]) }] });
    const lines = [
      HEADER_LINE,
      frameLine(10, 0),
      '{not json',
      badJoint,
      frameLine(5, 3), // t goes back
      HEADER_LINE, // a header after line 1
      'x'.repeat(10_000), // longer than maxLineBytes
      Buffer.from([0xff, 0xfe, 0x00, 0x41]).toString('latin1'),
      frameLine(20, 4),
    ];
    input.end(lines.join('\n') + '\n');
    await until(() => sink.ended === 1);
    expect(sink.frames.map((frame) => frame.frame)).toEqual([0, 4]);
    expect(sink.errors.map((error) => error.code)).toEqual(Array(6).fill('SOURCE_INVALID'));
    const messages = sink.errors.map((error) => error.message);
    expect(messages[0]).toMatch(/^stdin:3: not valid JSON/);
    expect(messages[1]).toBe('stdin:4: users[0].joints[0]: expected 9 numbers or null (line skipped)');
    expect(messages[2]).toBe("stdin:5: t: 5 is smaller than the previous frame's t (10) (line skipped)");
    expect(messages[3]).toBe('stdin:6: format: a header is only allowed on line 1 (line skipped)');
    expect(messages[4]).toBe('stdin:7: line longer than 4096 bytes, skipped');
    expect(messages[5]).toMatch(/^stdin:8: not valid JSON/);
  });

  it('must report a header whose extra key is nested too deep to write back, and keep its own header', async () => {
    const input = new PassThrough();
    const sink = collect();
    const source = createStdinSource({ input });
    await source.start(sink.events);
    input.end(`${HEADER_LINE.slice(0, -1)},"deep":${'['.repeat(40)}${']'.repeat(40)}}\n${frameLine(0, 0)}\n`);
    await until(() => sink.ended === 1);
    expect(sink.errors.map((error) => error.message)).toEqual(['stdin:1: deep: nested deeper than 32 levels; extra header values must be plain JSON a few levels deep (line skipped)']);
    expect(source.header.source).toBe('stdin');
    expect(sink.frames).toHaveLength(1);
  });

  it('must keep memory bounded for a huge line without a newline', async () => {
    const input = new PassThrough();
    const sink = collect();
    await createStdinSource({ input, maxLineBytes: 1024 }).start(sink.events);
    const chunk = Buffer.alloc(64 * 1024, 0x61);
    for (let i = 0; i < 64; i++) input.write(chunk);
    input.end('\n' + frameLine(0, 0) + '\n');
    await until(() => sink.ended === 1);
    expect(sink.errors).toHaveLength(1);
    expect(sink.frames).toHaveLength(1);
  });

  it('must read process stdin in a child process', async () => {
    const script = `
      import { createStdinSource } from './server/sources/StdinSource.ts';
      const source = createStdinSource();
      let frames = 0, errors = 0;
      await source.start({ onFrame: () => frames++, onError: () => errors++, onEnd: () => { console.log(JSON.stringify({ frames, errors })); } });
    `;
    const child = spawn(process.execPath, ['--import', 'tsx', '--input-type=module', '-e', script], { stdio: ['pipe', 'pipe', 'inherit'] });
    let out = '';
    child.stdout.on('data', (data: Buffer) => (out += data.toString()));
    child.stdin.end([HEADER_LINE, frameLine(0, 0), 'garbage', frameLine(33, 1)].join('\n') + '\n');
    const code = await new Promise<number | null>((resolve) => child.on('close', resolve));
    expect(code).toBe(0);
    expect(JSON.parse(out)).toEqual({ frames: 2, errors: 1 });
  });
});
