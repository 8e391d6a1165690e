import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { solveTwoBoneIk } from '../../src/synthesis/twoBoneIk';

describe('solveTwoBoneIk', () => {
  const root = new Vector3(0, 1, 0);
  const middle = new Vector3(0, 0.55, 0.05);
  const end = new Vector3(0, 0.1, 0);

  function solved(target: Vector3) {
    const upper = new Quaternion();
    const lower = new Quaternion();
    solveTwoBoneIk(root, middle, end, target, upper, lower);
    const knee = middle.clone().sub(root).applyQuaternion(upper).add(root);
    const ankle = end.clone().sub(middle).applyQuaternion(lower).add(knee);
    return { knee, ankle };
  }

  it('must bring the end onto a reachable target and keep the bone lengths', () => {
    for (const target of [new Vector3(0.1, 0.2, 0.1), new Vector3(-0.05, 0.15, -0.1), new Vector3(0, 0.4, 0.2)]) {
      const { knee, ankle } = solved(target);
      expect(ankle.distanceTo(target)).toBeLessThan(1e-4);
      expect(knee.distanceTo(root)).toBeCloseTo(middle.distanceTo(root), 5);
      expect(ankle.distanceTo(knee)).toBeCloseTo(end.distanceTo(middle), 5);
    }
  });

  it('must keep the knee bending to the side it bent before', () => {
    const { knee } = solved(new Vector3(0, 0.3, 0));
    expect(knee.z).toBeGreaterThan(0);
  });

  it('must stretch toward a target out of reach without breaking the chain', () => {
    const target = new Vector3(0, -1, 0);
    const { knee, ankle } = solved(target);
    expect(ankle.distanceTo(knee)).toBeCloseTo(end.distanceTo(middle), 5);
    expect(ankle.y).toBeLessThan(0.1);
  });
});
