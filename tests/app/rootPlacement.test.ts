import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { FLOOR_RISE_TIME_CONSTANT_S, HORIZONTAL_TIME_CONSTANT_S, RootPlacement } from '../../src/app/rootPlacement';
import { BONE_COUNT, BONE_INDEX } from '../../src/skeleton/canonicalSkeleton';

const REST = (() => {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let b = 0; b < BONE_COUNT; b++) rotations[b * 4 + 3] = 1;
  return rotations;
})();

describe('RootPlacement', () => {
  const out = new Float32Array(3);

  it('must centre the first pose horizontally and stand its feet on y = 0', () => {
    const placement = new RootPlacement();
    // The sensor's room: person 1.8 m away, floor 0.92 m below the sensor, hips at canonical rest height above it.
    placement.update([0.3, 0.08, 1.8], REST, 0, out);
    expect(out[0]).toBeCloseTo(0, 6);
    expect(out[2]).toBeCloseTo(0, 6);
    // Rest pose: hips 1.0 m above the floor.
    expect(out[1]).toBeCloseTo(1.0, 5);
  });

  it('must let a side step show and then drift back to the centre', () => {
    const placement = new RootPlacement();
    placement.update([0, 1, 0], REST, 0, out);
    placement.update([0.5, 1, 0], REST, 1 / 60, out);
    expect(out[0]).toBeGreaterThan(0.49);
    for (let i = 0; i < 60 * HORIZONTAL_TIME_CONSTANT_S * 5; i++) placement.update([0.5, 1, 0], REST, 1 / 60, out);
    expect(Math.abs(out[0])).toBeLessThan(0.01);
  });

  it('must follow the feet down at once, so they never sink below the ground', () => {
    const placement = new RootPlacement();
    placement.update([0, 1, 0], REST, 0, out);
    // The whole body 0.2 m lower (the person stepped off a step, or the sensor tilted).
    placement.update([0, 0.8, 0], REST, 1 / 60, out);
    expect(out[1]).toBeCloseTo(1.0, 5);
  });

  it('must lift the avatar in a jump and settle slowly', () => {
    const placement = new RootPlacement();
    placement.update([0, 1, 0], REST, 0, out);
    placement.update([0, 1.3, 0], REST, 1 / 60, out);
    expect(out[1]).toBeGreaterThan(1.29);
    for (let i = 0; i < 60 * FLOOR_RISE_TIME_CONSTANT_S * 6; i++) placement.update([0, 1.3, 0], REST, 1 / 60, out);
    expect(out[1]).toBeCloseTo(1.0, 2);
  });

  it('must stand on the lower foot when one leg is lifted', () => {
    const placement = new RootPlacement();
    const rotations = Float32Array.from(REST);
    new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), -Math.PI / 2).toArray(rotations, BONE_INDEX.leftUpperLeg * 4);
    placement.update([0, 1, 0], rotations, 0, out);
    expect(out[1]).toBeCloseTo(1.0, 5);
    // The FK positions are exposed for the overlay: the lifted knee is at hip height.
    expect(placement.positions[BONE_INDEX.leftLowerLeg * 3 + 1]).toBeCloseTo(placement.positions[BONE_INDEX.leftUpperLeg * 3 + 1], 5);
  });

  it('must start again after reset', () => {
    const placement = new RootPlacement();
    placement.update([0, 1, 0], REST, 0, out);
    placement.reset();
    placement.update([2, 1, 3], REST, 1 / 60, out);
    expect(out[0]).toBeCloseTo(0, 6);
    expect(Array.from(placement.offset)).toEqual([2, 0, 3].map((v, i) => (i === 1 ? expect.closeTo(0, 5) : v)));
  });
});
