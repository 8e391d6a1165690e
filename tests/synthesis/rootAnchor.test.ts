import { describe, expect, it } from 'vitest';
import { BONE_INDEX, REST_ROOT_POSITION } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINT_COUNT } from '../../src/skeleton/sensorJoints';
import { DatabaseFrames } from '../../src/synthesis/databaseFrames';
import { ANKLE_HEIGHT, FLOOR_DECAY, FLOOR_FROM_FEET_RATE, hangsFromNeck, RootAnchor, STANDING_FRACTION } from '../../src/synthesis/rootAnchor';
import { createCanonicalObservation, type CanonicalObservation } from '../../src/synthesis/toCanonical';
import { restClip } from '../motion/canonicalClips';
import { CANONICAL_PROPORTIONS, databaseFrom } from './synthesisTestKit';

const HALF_LIFE = 0.1;
/** The neck joint relative to the root in the drawn pose, metres (any fixed value will do). */
const NECK_ABOVE_ROOT = [0, 0.5, 0];

/** Reliable-joint mask [15] of the named joints. */
function reliableOf(...joints: (keyof typeof SENSOR_INDEX)[]): Uint8Array {
  const reliable = new Uint8Array(SENSOR_JOINT_COUNT);
  for (const joint of joints) reliable[SENSOR_INDEX[joint]] = 1;
  return reliable;
}

/** An observation with the sensed hips at `root` and the feet (ankles) at height `ankleY`. */
function sensedHips(root: readonly number[], ankleY: number): CanonicalObservation {
  const observation = createCanonicalObservation();
  observation.rootSensed = true;
  observation.boneSensed[BONE_INDEX.hips] = 1;
  observation.rootPosition.set(root);
  observation.jointPositions[SENSOR_INDEX.leftFoot * 3 + 1] = ankleY;
  observation.jointPositions[SENSOR_INDEX.rightFoot * 3 + 1] = ankleY + 0.05;
  return observation;
}

/** An observation with only the neck sensed, at `neck` (privacy mode without shoulders). */
function sensedNeck(neck: readonly number[]): CanonicalObservation {
  const observation = createCanonicalObservation();
  observation.jointPositions.set(neck, SENSOR_INDEX.neck * 3);
  return observation;
}

describe('rootAnchor', () => {
  const frames = new DatabaseFrames(databaseFrom([restClip('stand', 120, [0, 1, 0])]));
  const HIPS_AND_FEET = reliableOf('torso', 'leftHip', 'rightHip', 'leftFoot', 'rightFoot');
  const NECK = reliableOf('neck');

  it('must hang from the neck only when the hips are not sensed and the neck is', () => {
    expect(hangsFromNeck(sensedNeck([0, 1.5, 0]), NECK)).toBe(true);
    expect(hangsFromNeck(sensedNeck([0, 1.5, 0]), reliableOf('head'))).toBe(false);
    expect(hangsFromNeck(sensedHips([0, 1, 0], 0.08), reliableOf('neck', 'torso'))).toBe(false);
  });

  it('must put the hips where they are sensed', () => {
    const anchor = new RootAnchor(frames);
    anchor.place(sensedHips([0.1, 0.95, -2], 0.08), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, 1 / 30, [0, 0, 0], 0);
    expect([...anchor.position]).toEqual([...Float32Array.of(0.1, 0.95, -2)]);
  });

  it('must take a lower floor from the feet at once and a higher one only slowly', () => {
    const anchor = new RootAnchor(frames);
    const place = (ankleY: number) => anchor.place(sensedHips([0, 1, -2], ankleY), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, 1 / 30, [0, 0, 0], 0);
    place(0.08);
    expect(anchor.floorY).toBeCloseTo(0.08 - ANKLE_HEIGHT, 6);
    place(-0.02);
    expect(anchor.floorY).toBeCloseTo(-0.02 - ANKLE_HEIGHT, 6);
    // Both feet 20 cm higher (a step, or a jump): one frame moves the floor FLOOR_FROM_FEET_RATE of the way.
    place(0.18);
    expect(anchor.floorY).toBeCloseTo(-0.1 + FLOOR_FROM_FEET_RATE * 0.2, 6);
    for (let i = 0; i < 30; i++) place(0.18);
    expect(anchor.floorY).toBeLessThan(0);
  });

  it('must keep the hips of a seated person at least STANDING_FRACTION of standing height over the floor', () => {
    const anchor = new RootAnchor(frames);
    const dt = 1 / 30;
    const place = (neckY: number) => anchor.place(sensedNeck([0.2, neckY, -2]), NECK, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, NECK_ABOVE_ROOT, 0);
    const standingNeck = 1.5;
    for (let i = 0; i < 10; i++) place(standingNeck);
    const standingFloor = anchor.floorY;
    expect(anchor.position[1]).toBeCloseTo(standingNeck - NECK_ABOVE_ROOT[1], 6);
    expect(anchor.position[0]).toBeCloseTo(0.2, 6);
    // Sitting down lowers the neck by 40 cm for 2 s: the floor sinks at FLOOR_DECAY at most.
    const seconds = 2;
    for (let i = 0; i < seconds * 30; i++) place(standingNeck - 0.4);
    expect(anchor.floorY).toBeCloseTo(standingFloor - FLOOR_DECAY * seconds, 6);
    expect(anchor.position[1] - anchor.floorY).toBeGreaterThanOrEqual(REST_ROOT_POSITION[1] * STANDING_FRACTION - 1e-6);
    expect(anchor.position[1]).toBeGreaterThan(standingNeck - 0.4 - NECK_ABOVE_ROOT[1]);
    // Standing up raises the floor again at once.
    place(standingNeck);
    expect(anchor.floorY).toBeCloseTo(standingFloor, 6);
  });

  it('must go on where the hips were going at a switch from the sensed hips to the neck', () => {
    // The hips move at 0.5 m/s; the neck moves alike but hangs the body 10 cm further on. The
    // frame of the switch continues the motion instead of jumping the 10 cm.
    const dt = 1 / 30;
    const speed = 0.5;
    const anchor = new RootAnchor(frames);
    const xs: number[] = [];
    for (let i = 0; i <= 10; i++) {
      const x = speed * i * dt;
      if (i < 10) anchor.place(sensedHips([x, 1, -2], 0.08), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, [0, 0, 0], 0);
      else anchor.place(sensedNeck([x + 0.1, 1.5, -2]), NECK, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, NECK_ABOVE_ROOT, 0);
      xs.push(anchor.position[0]);
    }
    expect((xs[10] - xs[9]) / dt).toBeCloseTo(speed, 4);
    expect((xs[9] - xs[8]) / dt).toBeCloseTo(speed, 4);
  });

  it('must not throw the hips back or past the new source after a switch between sources 10 cm apart', () => {
    // Still hips, then the neck hangs the body 10 cm further on: the hips glide there.
    const dt = 1 / 30;
    const anchor = new RootAnchor(frames);
    for (let i = 0; i < 10; i++) anchor.place(sensedHips([0, 1, -2], 0.08), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, [0, 0, 0], 0);
    const start = anchor.position[0];
    let previous = start;
    for (let i = 0; i < 60; i++) {
      anchor.place(sensedNeck([0.1, 1.5, -2]), NECK, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, NECK_ABOVE_ROOT, 0);
      const x = anchor.position[0];
      expect(x).toBeGreaterThanOrEqual(previous - 1e-6);
      expect(x).toBeLessThanOrEqual(start + 0.1 + 1e-3);
      previous = x;
    }
    expect(previous).toBeCloseTo(start + 0.1, 2);
  });

  it('must decay the offset of a switch to the target over a few half-lives', () => {
    const dt = 1 / 30;
    const anchor = new RootAnchor(frames);
    for (let i = 0; i < 5; i++) anchor.place(sensedHips([0, 1, -2], 0.08), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, [0, 0, 0], 0);
    for (let i = 0; i < 30; i++) anchor.place(sensedNeck([0.1, 1.5, -2]), NECK, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, NECK_ABOVE_ROOT, 0);
    expect(anchor.position[0]).toBeCloseTo(0.1, 4);
  });

  it('must stand the body at the segment height over the floor when nothing anchors it', () => {
    const anchor = new RootAnchor(frames);
    const dt = 1 / 30;
    anchor.place(sensedHips([0.3, 0.9, -2], -0.02), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, dt, [0, 0, 0], 0);
    const floor = anchor.floorY;
    const nothing = createCanonicalObservation();
    for (let i = 1; i < 60; i++) anchor.place(nothing, new Uint8Array(SENSOR_JOINT_COUNT), CANONICAL_PROPORTIONS, i, i - 1, HALF_LIFE, dt, [0, 0, 0], 0);
    // The rest clip stands still with its hips 1 m above its floor.
    expect(anchor.position[0]).toBeCloseTo(0.3, 6);
    expect(anchor.position[1]).toBeCloseTo(floor + 1, 3);
  });

  it('must forget the floor on reset', () => {
    const anchor = new RootAnchor(frames);
    anchor.place(sensedHips([0, 1, -2], 0.3), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, 1 / 30, [0, 0, 0], 0);
    anchor.reset();
    expect(anchor.floorY).toBe(0);
    anchor.place(sensedHips([0, 1, -2], 0.5), HIPS_AND_FEET, CANONICAL_PROPORTIONS, 0, -1, HALF_LIFE, 1 / 30, [0, 0, 0], 0);
    expect(anchor.floorY).toBeCloseTo(0.5 - ANKLE_HEIGHT, 6);
  });
});
