import { describe, expect, it } from 'vitest';
import { Vector3 } from 'three';
import { BONE_COUNT, BONE_INDEX, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { forwardKinematics } from '../../src/skeleton/forwardKinematics';
import { FootLock, legAnkle, LOCK_BLEND, UNLOCK_RADIUS } from '../../src/synthesis/footLock';
import { axisAngle } from '../math/quaternionHelpers';

const LEFT = 1;
const NOTHING_SENSED = new Uint8Array(BONE_COUNT);

/** Rest pose with both knees bent 40°, so a held foot stays within the leg's reach. */
function crouchRotations(): Float32Array {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  for (const [upper, lower] of [[BONE_INDEX.leftUpperLeg, BONE_INDEX.leftLowerLeg], [BONE_INDEX.rightUpperLeg, BONE_INDEX.rightLowerLeg]]) {
    rotations.set(axisAngle([1, 0, 0], -0.35), upper * 4);
    rotations.set(axisAngle([1, 0, 0], 0.7), lower * 4);
  }
  return rotations;
}

/** Drives the lock with the body walking along +x at `speed` m/s; returns the left ankle per frame and the lock state. */
function walk(lock: FootLock, contactsPerFrame: number[], speed: number) {
  const dt = 1 / 30;
  const ankles: number[][] = [];
  const locked: boolean[] = [];
  const positions = new Float32Array(BONE_COUNT * 3);
  contactsPerFrame.forEach((contacts, i) => {
    const root = Float32Array.from([speed * dt * i, 0.95, 0]);
    lock.apply(contacts, NOTHING_SENSED, crouchRotations(), root, REST_OFFSETS, dt, positions);
    ankles.push(Array.from(positions.subarray(BONE_INDEX.leftFoot * 3, BONE_INDEX.leftFoot * 3 + 3)));
    locked.push(lock.isLocked(0));
  });
  return { ankles, locked };
}

describe('FootLock', () => {
  it('must hold a planted foot while the body moves, then let it go without a jump', () => {
    const frames = [...Array(12).fill(LEFT), ...Array(20).fill(0)];
    const { ankles } = walk(new FootLock(), frames, 0.3);
    // Blended in over LOCK_BLEND, then held: the ankle stays put while the root walks on.
    const heldFrom = Math.ceil(LOCK_BLEND * 30) + 1;
    for (let i = heldFrom + 1; i < 12; i++) expect(Math.abs(ankles[i][0] - ankles[heldFrom][0])).toBeLessThan(1e-4);
    // Released: back to the walking body over the blend, with no jump in position or speed.
    const bodyStep = 0.3 / 30;
    const step = (i: number) => ankles[i][0] - ankles[i - 1][0];
    expect(step(12)).toBeLessThan(bodyStep * 2);
    for (let i = 13; i < frames.length; i++) expect(Math.abs(step(i) - step(i - 1))).toBeLessThan(bodyStep * 3);
    expect(step(frames.length - 1)).toBeCloseTo(bodyStep, 4); // following the body again
  });

  it('must not lock again after a release past UNLOCK_RADIUS until the segment lifts the foot', () => {
    // Planted throughout while the body walks 2 m/s: the leg over-stretches and the lock lets go.
    const frames = Array(30).fill(LEFT);
    const { locked } = walk(new FootLock(), frames, 2);
    const released = locked.findIndex((l, i) => i > 0 && !l && locked[i - 1]);
    expect(released).toBeGreaterThan(0);
    expect(released).toBeLessThan(Math.ceil((UNLOCK_RADIUS / 2) * 30) + 3);
    expect(locked.slice(released).every((l) => !l)).toBe(true);
    // A lift, then a new contact: locks again.
    const again = walk(new FootLock(), [...frames, 0, LEFT, LEFT], 2);
    expect(again.locked[again.locked.length - 1]).toBe(true);
  });

  it('must let a foot go once the segment\'s own leg is UNLOCK_RADIUS from it, though the output\'s leg carries the lock', () => {
    // After a segment switch the synthesizer inertializes from the pose drawn last, locked legs
    // included: here the output rotations are fed back unchanged from frame to frame, so the
    // output's own ankle stays on the lock point however far the body walks (1 m/s).
    const lock = new FootLock();
    const segment = crouchRotations();
    const output = crouchRotations();
    const positions = new Float32Array(BONE_COUNT * 3);
    const dt = 1 / 30;
    let released = -1;
    let largestTilt = 0;
    for (let i = 0; i < 30; i++) {
      const root = Float32Array.from([(1 * i) / 30, 0.95, 0]);
      lock.apply(LEFT, NOTHING_SENSED, output, root, REST_OFFSETS, dt, positions, segment);
      if (released < 0 && i > 0 && !lock.isLocked(0)) released = i;
      const hip = BONE_INDEX.leftUpperLeg * 3;
      const ankle = BONE_INDEX.leftFoot * 3;
      const tilt = Math.atan2(Math.abs(positions[hip] - positions[ankle]), positions[hip + 1] - positions[ankle + 1]);
      largestTilt = Math.max(largestTilt, (tilt * 180) / Math.PI);
    }
    // The segment's ankle walks with the body: it is UNLOCK_RADIUS from the lock point after 0.25 s.
    expect(released).toBeGreaterThan(0);
    expect(released).toBeLessThanOrEqual(Math.ceil(UNLOCK_RADIUS * 30) + 1);
    // The leg never tilts much past asin(UNLOCK_RADIUS / leg length) ≈ 18°: no lean about the foot.
    expect(largestTilt).toBeLessThan(22);
  });

  it('must not modify the segment rotations it measures against', () => {
    const segment = crouchRotations();
    const before = segment.slice();
    const lock = new FootLock();
    const rotations = crouchRotations();
    for (let i = 0; i < 20; i++) lock.apply(LEFT, NOTHING_SENSED, rotations, Float32Array.from([i / 30, 0.95, 0]), REST_OFFSETS, 1 / 30, new Float32Array(BONE_COUNT * 3), segment);
    expect(segment).toEqual(before);
  });
});

describe('legAnkle', () => {
  it('must put the ankle where forward kinematics puts it', () => {
    const rotations = crouchRotations();
    rotations.set(axisAngle([0, 1, 0.3], 0.7), BONE_INDEX.hips * 4);
    const root = [0.2, 0.9, -1.5];
    const positions = new Float32Array(BONE_COUNT * 3);
    forwardKinematics(rotations, root, REST_OFFSETS, positions, new Float32Array(BONE_COUNT * 4));
    for (const [upper, foot] of [[BONE_INDEX.leftUpperLeg, BONE_INDEX.leftFoot], [BONE_INDEX.rightUpperLeg, BONE_INDEX.rightFoot]]) {
      const ankle = legAnkle(rotations, rotations, root, REST_OFFSETS, upper, new Vector3());
      expect(ankle.distanceTo(new Vector3().fromArray(positions, foot * 3))).toBeLessThan(1e-6);
    }
  });
});
