import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { PRIVACY_KEEP, SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { HoldFiller } from '../../src/synthesis/holdFiller';
import { Synthesizer } from '../../src/synthesis/Synthesizer';
import { SynthesisPipeline } from '../../src/synthesis/SynthesisPipeline';
import type { SensorFrame } from '../../src/synthesis/sensorFrame';
import { smallClips } from '../database/smallDatabase';
import { sensorFrameOfPose, smallDatabase } from './synthesisTestKit';

/** A pose the database holds: the first frame of its first clip. */
function standingPose(): Float32Array {
  return smallClips()[0].rotations.slice(0, BONE_COUNT * 4);
}

/** Distance (mm) between joint j of two [15×3] position arrays. */
function gap(a: Float32Array, b: Float32Array, j: number): number {
  return Math.hypot(a[j * 3] - b[j * 3], a[j * 3 + 1] - b[j * 3 + 1], a[j * 3 + 2] - b[j * 3 + 2]);
}

/** Feeds the same frame `count` times at 30 fps from time 0; returns the last output. */
function feed(pipeline: SynthesisPipeline, frame: SensorFrame, count: number) {
  let output = pipeline.processFrame(frame, 0);
  for (let i = 1; i < count; i++) output = pipeline.processFrame(frame, (i * 1000) / 30);
  return output;
}

describe('SynthesisPipeline', () => {
  const database = smallDatabase();
  const frame = sensorFrameOfPose(standingPose(), [0, 1, -2.5]);

  it('must put the predicted joints where a clean, still sensor sees them once it has warmed up', () => {
    const output = feed(new SynthesisPipeline(database), frame, 90);
    expect([...output.jointReliable]).toEqual(new Array(SENSOR_JOINT_COUNT).fill(1));
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) expect(gap(output.predictedPositions, frame.positions, j)).toBeLessThan(30);
    expect(output.boneSource[BONE_INDEX.leftUpperArm]).toBe(SOURCE_SENSOR);
    expect(output.segment).toBeGreaterThanOrEqual(0);
  });

  it('must not modify the input frame', () => {
    const copy = { positions: frame.positions.slice(), confidences: frame.confidences.slice(), orientations: frame.orientations.slice() };
    feed(new SynthesisPipeline(database), frame, 10);
    expect(frame.positions).toEqual(copy.positions);
    expect(frame.confidences).toEqual(copy.confidences);
    expect(frame.orientations).toEqual(copy.orientations);
  });

  it('must mark only the joints privacy lets through as reliable in privacy mode, and all again when it is off', () => {
    const pipeline = new SynthesisPipeline(database, { privacy: true });
    const output = feed(pipeline, frame, 30);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) if (PRIVACY_KEEP[j] === 0) expect(output.jointReliable[j]).toBe(0);
    expect(output.jointReliable.some((r) => r === 1)).toBe(true);
    pipeline.configure({ privacy: false });
    expect([...pipeline.processFrame(frame, 1000).jointReliable]).toEqual(new Array(SENSOR_JOINT_COUNT).fill(1));
  });

  it('must use the filler it is asked for and refuse a K out of range', () => {
    expect(new SynthesisPipeline(database).filler).toBeInstanceOf(Synthesizer);
    const hold = new SynthesisPipeline(database, {}, { filler: 'hold' });
    expect(hold.filler).toBeInstanceOf(HoldFiller);
    expect(hold.fillerKind).toBe('hold');
    expect(feed(hold, frame, 5).segment).toBe(-1);
    const pipeline = new SynthesisPipeline(database);
    expect(() => pipeline.configure({ k: 0 })).toThrow(RangeError);
    expect(() => pipeline.configure({ k: 65 })).toThrow(RangeError);
    expect(() => pipeline.configure({ halfLife: 0 })).toThrow(RangeError);
    expect(() => new SynthesisPipeline(database, { halfLife: 2.5 })).toThrow(RangeError);
  });

  it('must give the same output after reset as a new pipeline', () => {
    const moving = sensorFrameOfPose(standingPose(), [0.3, 1, -2]);
    const reused = new SynthesisPipeline(database);
    feed(reused, moving, 40);
    reused.reset();
    const a = feed(reused, frame, 20);
    const first = { positions: a.predictedPositions.slice(), rotations: a.rotations.slice() };
    const b = feed(new SynthesisPipeline(database), frame, 20);
    expect(b.predictedPositions).toEqual(first.positions);
    expect(b.rotations).toEqual(first.rotations);
  });
});

describe('SynthesisPipeline smoothing', () => {
  const database = smallDatabase();

  /** Third-difference jitter (mm per frame³, summed) of a predicted joint over 150 frames of a still pose with seeded noise. */
  function handJitter(privacy: boolean): number {
    const pose = smallClips()[0].rotations.slice(0, BONE_COUNT * 4);
    const clean = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    const pipeline = new SynthesisPipeline(database, { privacy });
    let seed = 3;
    const uniform = () => (seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5;
    const hand = SENSOR_INDEX.rightHand * 3;
    const xs: number[] = [];
    for (let f = 0; f < 150; f++) {
      for (let i = 0; i < frame.positions.length; i++) frame.positions[i] = clean.positions[i] + 12 * uniform();
      const output = pipeline.processFrame(frame, (f * 1000) / 30);
      xs.push(output.predictedPositions[hand]);
    }
    let sum = 0;
    for (let f = 60; f < xs.length; f++) sum += Math.abs(xs[f] - 3 * xs[f - 1] + 3 * xs[f - 2] - xs[f - 3]);
    return sum;
  }

  it('must smooth the sent joints more when the whole body hangs from them (privacy mode)', () => {
    expect(handJitter(true)).toBeLessThan(0.8 * handJitter(false));
  });
});
