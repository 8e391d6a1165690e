import { describe, expect, it } from 'vitest';
import { formatFrameLine, formatHeaderLine } from '../../src/recording/formatRecording';
import { parseFrameLine, parseHeaderLine, parseRecordingText } from '../../src/recording/parseRecordingLine';
import { readRecordingFile } from '../../src/recording/readRecordingFile';
import type { RecordedFrame, RecordedJoint } from '../../src/recording/recordingTypes';
import { SENSOR_JOINTS } from '../../src/skeleton/sensorJoints';

function randomFrame(t: number, index: number, random: () => number): RecordedFrame {
  const joint = (): RecordedJoint => {
    if (random() < 0.1) return null;
    return [random() * 2000 - 1000, random() * 2000, 1500 + random() * 2000, random(), random() - 0.5, random() - 0.5, random() - 0.5, random(), random()];
  };
  return {
    t,
    frame: index,
    users: [
      {
        id: 1 + index,
        state: 'tracked',
        joints: Array.from({ length: 15 }, joint),
        truth: { positions: Array.from({ length: 15 }, () => [random() * 1000, random() * 1000, random() * 1000]), corrupt: [3, 0] },
      },
    ],
  };
}

function seeded(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
}

describe('formatRecording', () => {
  it('must write lines the reader accepts, equal to the input within the documented rounding', () => {
    const random = seeded(1);
    let t = 0;
    for (let i = 0; i < 200; i++) {
      t += random() * 40;
      const frame = randomFrame(t, i, random);
      const back = parseFrameLine(formatFrameLine(frame));
      expect(back.t).toBeCloseTo(frame.t, 3);
      for (let j = 0; j < 15; j++) {
        const original = frame.users[0].joints[j];
        const read = back.users[0].joints[j];
        if (original === null) {
          expect(read).toBeNull();
          continue;
        }
        expect(read).not.toBeNull();
        for (let k = 0; k < 3; k++) expect(Math.abs(read![k] - original[k])).toBeLessThanOrEqual(0.05 + 1e-9);
        for (const k of [3, 8]) expect(Math.abs(read![k] - original[k])).toBeLessThanOrEqual(0.0005 + 1e-12);
        for (const k of [4, 5, 6, 7]) expect(Math.abs(read![k] - original[k])).toBeLessThanOrEqual(0.00005 + 1e-12);
      }
      expect(back.users[0].truth?.corrupt).toEqual([3, 0]);
    }
  });

  it('must be idempotent: writing what was read gives the same bytes', () => {
    const random = seeded(2);
    for (let i = 0; i < 100; i++) {
      const once = formatFrameLine(randomFrame(i * 33.3333, i, random));
      expect(formatFrameLine(parseFrameLine(once))).toBe(once);
    }
  });

  it('must reproduce the tiny fixtures byte for byte', async () => {
    const { readFile } = await import('node:fs/promises');
    for (const file of ['tests/fixtures/tiny/tiny.skel.jsonl', 'tests/fixtures/tiny/two-users-truth.skel.jsonl']) {
      const text = await readFile(file, 'utf8');
      const { header, frames } = await readRecordingFile(file);
      expect([formatHeaderLine(header), ...frames.map((frame) => formatFrameLine(frame))].join('\n') + '\n').toBe(text);
    }
  });

  it('must drop truth when asked and keep keys in spec order', () => {
    const frame = randomFrame(10, 0, seeded(3));
    const line = formatFrameLine(frame, { includeTruth: false });
    expect(line).not.toContain('truth');
    expect(line.startsWith('{"t":10,"frame":0,"users":[{"id":1,"state":"tracked","joints":[')).toBe(true);
  });

  it('must keep huge and tiny numbers finite and valid', () => {
    const joint: RecordedJoint = [1e300, -1e-9, 123456789.987, 1, 0, 0, 0, 1, 0];
    const frame: RecordedFrame = { t: 1e15, frame: 0, users: [{ id: 1, state: 'lost', joints: Array.from({ length: 15 }, () => joint) }] };
    const back = parseFrameLine(formatFrameLine(frame));
    expect(back.users[0].joints[0]).toEqual([1e300, 0, 123456790, 1, 0, 0, 0, 1, 0]);
  });

  it('must write back extra keys named like Object.prototype members', () => {
    const text = `${JSON.stringify({ format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: SENSOR_JOINTS, source: 's' }).slice(0, -1)},"constructor":{"a":1},"toString":"x","__proto__":{"polluted":true}}`;
    const header = parseHeaderLine(text);
    const line = formatHeaderLine(header);
    expect(line.endsWith(',"source":"s","constructor":{"a":1},"toString":"x","__proto__":{"polluted":true}}')).toBe(true);
    expect(Object.keys(parseHeaderLine(line).extra ?? {})).toEqual(['constructor', 'toString', '__proto__']);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('must write the header with extra keys after the spec keys', () => {
    const header = parseHeaderLine(JSON.stringify({ clip: 'x', format: 'skeleton-recording', version: 1, fps: 30, units: 'mm', joints: SENSOR_JOINTS, source: 's' }));
    const line = formatHeaderLine(header);
    expect(line.startsWith('{"format":"skeleton-recording","version":1,"fps":30,"units":"mm","joints":["head",')).toBe(true);
    expect(line.endsWith(',"source":"s","clip":"x"}')).toBe(true);
    expect(parseRecordingText(line).header.extra).toEqual({ clip: 'x' });
  });
});
