import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { SOURCE_REPLACED, SOURCE_SENSOR } from '../../src/synthesis/boneSource';
import { GATE, MAX_OFFSET, RESTART_AFTER, SensorSites, SITE_FRAME_BONE, WARM_UP_SAMPLES } from '../../src/synthesis/sensorSites';
import { SynthesisPipeline } from '../../src/synthesis/SynthesisPipeline';
import { BONE_INDEX as B } from '../../src/skeleton/canonicalSkeleton';
import { smallClips } from '../database/smallDatabase';
import { sensorFrameOfPose, smallDatabase } from './synthesisTestKit';

/** Every bone turned 90° about y, a second set turned 30° about x: a frame the corrections must follow. */
function worldOf(q: Quaternion): Float32Array {
  const world = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) q.toArray(world as unknown as number[], b * 4);
  return world;
}
const turned = worldOf(new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2));
const tilted = worldOf(new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 6));
const allSensor = new Uint8Array(BONE_COUNT).fill(SOURCE_SENSOR);
const allReliable = new Uint8Array(SENSOR_JOINT_COUNT).fill(1);

/** The site displacement of joint j, in its frame bone's frame (metres): up to 6 cm, different per joint. */
function displacement(j: number): Vector3 {
  return new Vector3(0.01 * ((j % 3) - 1), -0.06 + 0.004 * j, 0.02 * ((j % 2) - 0.5));
}

/** Canonical site joints (a line of points) and where a tracker with the displaced sites would see them under `world`. */
function scene(world: Float32Array): { predicted: Float64Array; sensed: Float64Array } {
  const predicted = new Float64Array(SENSOR_JOINT_COUNT * 3);
  const sensed = new Float64Array(SENSOR_JOINT_COUNT * 3);
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
    const q = new Quaternion().fromArray(world as unknown as number[], SITE_FRAME_BONE[j] * 4);
    const d = displacement(j).applyQuaternion(q);
    predicted.set([0.1 * j, 1 + 0.05 * j, -2], j * 3);
    sensed.set([0.1 * j + d.x, 1 + 0.05 * j + d.y, -2 + d.z], j * 3);
  }
  return { predicted, sensed };
}

/** One frame as the pipeline runs it: the canonical sites, the corrections applied, then learned from. */
function step(sites: SensorSites, world: Float32Array, reliable = allReliable, sources = allSensor, sensedShift = 0): Float64Array {
  const { predicted, sensed } = scene(world);
  for (let i = 0; i < sensed.length; i += 3) sensed[i] += sensedShift;
  sites.apply(world, predicted);
  sites.learn(predicted, sensed, reliable, sources, world);
  return predicted;
}

function worstGap(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let j = 0; j < SENSOR_JOINT_COUNT; j++) worst = Math.max(worst, Math.hypot(a[j * 3] - b[j * 3], a[j * 3 + 1] - b[j * 3 + 1], a[j * 3 + 2] - b[j * 3 + 2]));
  return worst;
}

describe('SensorSites', () => {
  it('must learn where a tracker puts each joint, in the frame of the bone that carries it', () => {
    const sites = new SensorSites();
    for (let f = 0; f < WARM_UP_SAMPLES; f++) step(sites, f % 2 === 0 ? turned : tilted);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) {
      const d = displacement(j);
      expect(Math.hypot(sites.offsets[j * 3] - d.x, sites.offsets[j * 3 + 1] - d.y, sites.offsets[j * 3 + 2] - d.z)).toBeLessThan(1e-6);
    }
    // Applied under a pose it never saw, the joints land where that tracker would put them.
    const other = worldOf(new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), -0.8));
    const { predicted, sensed } = scene(other);
    sites.apply(other, predicted);
    expect(worstGap(predicted, sensed)).toBeLessThan(1e-6);
  });

  it('must not learn from a joint that is not reliable or whose bone the sensor did not give', () => {
    const sites = new SensorSites();
    const reliable = allReliable.slice();
    reliable[SENSOR_INDEX.leftHand] = 0;
    const sources = allSensor.slice();
    sources[BONE_INDEX.rightLowerArm] = SOURCE_REPLACED;
    for (let f = 0; f < 40; f++) step(sites, turned, reliable, sources);
    expect(sites.samples[SENSOR_INDEX.leftHand]).toBe(0);
    expect(sites.samples[SENSOR_INDEX.rightHand]).toBe(0);
    expect(sites.samples[SENSOR_INDEX.leftElbow]).toBe(40);
    const { predicted } = scene(turned);
    const applied = predicted.slice();
    sites.apply(turned, applied);
    for (const j of [SENSOR_INDEX.leftHand, SENSOR_INDEX.rightHand]) for (let c = 0; c < 3; c++) expect(applied[j * 3 + c]).toBe(predicted[j * 3 + c]);
  });

  it('must ignore a failure the cues missed, and learn again when the site has really moved', () => {
    const sites = new SensorSites();
    for (let f = 0; f < WARM_UP_SAMPLES + 30; f++) step(sites, turned);
    const learned = sites.offsets.slice();
    // A joint 20 cm off for a while (a missed jump or a swap) does not move the sites.
    for (let f = 0; f < RESTART_AFTER - 1; f++) step(sites, turned, allReliable, allSensor, GATE + 0.12);
    expect(worstGap(sites.offsets, learned)).toBe(0);
    // Off for longer than that, every site warms up again on what the sensor now shows (within MAX_OFFSET).
    for (let f = 0; f < 1 + WARM_UP_SAMPLES; f++) step(sites, turned, allReliable, allSensor, GATE + 0.12);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) expect(Math.hypot(sites.offsets[j * 3], sites.offsets[j * 3 + 1], sites.offsets[j * 3 + 2])).toBeLessThanOrEqual(MAX_OFFSET + 1e-9);
    expect(worstGap(sites.offsets, learned)).toBeGreaterThan(0.05);
  });

  it('must bring a Kinect v1 style neck (at the shoulder centre, 5 cm low) onto the output within 5 mm', () => {
    const pose = smallClips()[0].rotations.slice(0, BONE_COUNT * 4);
    const frame = sensorFrameOfPose(pose, [0, 1, -2.5]);
    // Sensor space is mm with y up.
    frame.positions[SENSOR_INDEX.neck * 3 + 1] -= 50;
    const pipeline = new SynthesisPipeline(smallDatabase());
    const neckGap = (output: { predictedPositions: Float32Array }) => {
      const n = SENSOR_INDEX.neck * 3;
      return Math.hypot(output.predictedPositions[n] - frame.positions[n], output.predictedPositions[n + 1] - frame.positions[n + 1], output.predictedPositions[n + 2] - frame.positions[n + 2]);
    };
    let output = pipeline.processFrame(frame, 0);
    const first = neckGap(output);
    for (let i = 1; i < 150; i++) output = pipeline.processFrame(frame, (i * 1000) / 30);
    expect(output.jointReliable[SENSOR_INDEX.neck]).toBe(1);
    expect(output.boneSource[B.upperChest]).toBe(SOURCE_SENSOR);
    expect(neckGap(output)).toBeLessThan(5);
    expect(first).toBeGreaterThan(neckGap(output));
  });
});
