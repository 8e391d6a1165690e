import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { MAX_BLEND_GAP_MS, MAX_EASE_GAP_MS, MAX_LEAD, PoseInterpolator } from '../../src/app/poseInterpolator';
import { BONE_COUNT } from '../../src/skeleton/canonicalSkeleton';

function pose(angle: number, x: number): { root: Float32Array; rotations: Float32Array } {
  const rotations = new Float32Array(BONE_COUNT * 4);
  const q = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), angle);
  for (let b = 0; b < BONE_COUNT; b++) q.toArray(rotations, b * 4);
  return { root: Float32Array.of(x, 1, 0), rotations };
}

/** Angle of bone b's rotation about y, radians. */
function yAngle(rotations: Float32Array, b: number): number {
  return 2 * Math.atan2(rotations[b * 4 + 1], rotations[b * 4 + 3]);
}

describe('PoseInterpolator', () => {
  const root = new Float32Array(3);
  const rotations = new Float32Array(BONE_COUNT * 4);

  it('must report no pose before the first push and leave outputs untouched', () => {
    const interpolator = new PoseInterpolator();
    root.fill(7);
    expect(interpolator.sample(0, root, rotations)).toBe(false);
    expect(Array.from(root)).toEqual([7, 7, 7]);
    expect(interpolator.hasPose).toBe(false);
  });

  it('must show the first pose as it is', () => {
    const interpolator = new PoseInterpolator();
    const first = pose(0.4, 0.2);
    interpolator.push(first.root, first.rotations, 0, 100);
    expect(interpolator.sample(100, root, rotations)).toBe(true);
    expect(Array.from(root)).toEqual(Array.from(first.root));
    expect(Array.from(rotations)).toEqual(Array.from(first.rotations));
  });

  it('must show the newest pose as it arrives, not one sensor interval later', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0, 0);
    const b = pose(0.6, 0.3);
    interpolator.push(a.root, a.rotations, 0, 1000);
    interpolator.push(b.root, b.rotations, 33.3, 1033);
    interpolator.sample(1033, root, rotations);
    expect(root[0]).toBeCloseTo(0.3, 6);
    expect(yAngle(rotations, 5)).toBeCloseTo(0.6, 5);
  });

  it('must carry the last step on between poses: lerp root, slerp rotations past the newest', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0, 0);
    const b = pose(0.6, 0.3);
    interpolator.push(a.root, a.rotations, 0, 1000);
    interpolator.push(b.root, b.rotations, 33.3, 1033);
    interpolator.sample(1033 + 33.3 / 2, root, rotations);
    expect(interpolator.lead(1033 + 33.3 / 2)).toBeCloseTo(0.5, 9);
    expect(root[0]).toBeCloseTo(0.45, 5);
    expect(yAngle(rotations, 5)).toBeCloseTo(0.9, 5);
    // Unit length is kept (slerp, not a component lerp).
    expect(Math.hypot(...rotations.subarray(20, 24))).toBeCloseTo(1, 6);
  });

  it('must meet the next pose where a steady motion has got to, so the display moves on evenly', () => {
    const interpolator = new PoseInterpolator();
    const shown: number[] = [];
    for (let i = 0; i < 4; i++) {
      const p = pose(0.1 * i, 0.03 * i);
      interpolator.push(p.root, p.rotations, i * 33, i * 33);
      for (const at of [i * 33, i * 33 + 16.5]) {
        interpolator.sample(at, root, rotations);
        shown.push(root[0]);
      }
    }
    // From the second pose on, every display frame (60 Hz) moves half a sensor step.
    const steps = shown.slice(2).map((x, i, all) => (i === 0 ? Number.NaN : x - all[i - 1])).slice(1);
    for (const step of steps) expect(step).toBeCloseTo(0.015, 6);
  });

  it('must hold after MAX_LEAD of an interval when no new pose comes', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0, 0);
    const b = pose(0, 0.3);
    interpolator.push(a.root, a.rotations, 0, 0);
    interpolator.push(b.root, b.rotations, 30, 30);
    interpolator.sample(30 + 1000, root, rotations);
    expect(interpolator.lead(30 + 1000)).toBe(MAX_LEAD);
    expect(root[0]).toBeCloseTo(0.3 + 0.3 * MAX_LEAD, 6);
  });

  it('must take the short way between q and −q', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0.2, 0);
    const b = pose(0.4, 0);
    for (let i = 0; i < b.rotations.length; i++) b.rotations[i] = -b.rotations[i];
    interpolator.push(a.root, a.rotations, 0, 0);
    interpolator.push(b.root, b.rotations, 30, 30);
    interpolator.sample(45, root, rotations);
    const q = new Quaternion().fromArray(rotations, 0);
    const expected = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 0.5);
    expect(Math.abs(q.dot(expected))).toBeCloseTo(1, 6);
  });

  it('must not carry motion across a long gap (a stall, a reconnect)', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0, 0);
    const b = pose(0, 1);
    interpolator.push(a.root, a.rotations, 0, 0);
    interpolator.push(b.root, b.rotations, MAX_EASE_GAP_MS + 1, 300);
    interpolator.sample(320, root, rotations);
    expect(root[0]).toBe(1);
    expect(interpolator.lead(320)).toBe(0);
  });

  it('must ease from the pose on screen to the newest over the interval of a slow source (a camera at 2 poses/s)', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0, 0);
    const b = pose(Math.PI / 2, 1);
    const c = pose(Math.PI / 2, 2);
    interpolator.push(a.root, a.rotations, 0, 0);
    interpolator.push(b.root, b.rotations, 500, 500);
    // Not shown at once (that would jump half a second of motion), nor carried past it.
    interpolator.sample(500, root, rotations);
    expect(root[0]).toBeCloseTo(0, 6);
    interpolator.sample(750, root, rotations);
    expect(root[0]).toBeCloseTo(0.5, 6);
    expect(yAngle(rotations, 3)).toBeCloseTo(Math.PI / 4, 5);
    // The next pose arrives halfway through an ease: the new ease starts where the display is.
    interpolator.push(c.root, c.rotations, 1000, 900);
    interpolator.sample(900, root, rotations);
    expect(root[0]).toBeCloseTo(0.8, 5);
    interpolator.sample(1400, root, rotations);
    expect(root[0]).toBeCloseTo(2, 6);
    interpolator.sample(2000, root, rotations);
    expect(root[0]).toBeCloseTo(2, 6);
  });

  it('must not modify its inputs, and forget everything on reset', () => {
    const interpolator = new PoseInterpolator();
    const a = pose(0.5, 0.1);
    const copy = Float32Array.from(a.rotations);
    interpolator.push(a.root, a.rotations, 0, 0);
    interpolator.sample(10, root, rotations);
    rotations.fill(0);
    expect(Array.from(a.rotations)).toEqual(Array.from(copy));
    interpolator.reset();
    expect(interpolator.hasPose).toBe(false);
  });
});
