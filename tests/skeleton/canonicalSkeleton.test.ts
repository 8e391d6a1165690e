import { describe, expect, it } from 'vitest';
import {
  BONE_COUNT,
  BONE_INDEX,
  BONE_MIRROR,
  BONE_PARENT,
  BONE_PARENT_NAME,
  CANONICAL_BONES,
  REST_END_SITES,
  REST_OFFSETS,
  REST_ROOT_POSITION,
} from '../../src/skeleton/canonicalSkeleton';

describe('canonicalSkeleton', () => {
  it('must index every bone by its position in CANONICAL_BONES', () => {
    expect(BONE_COUNT).toBe(22);
    expect(new Set(CANONICAL_BONES).size).toBe(BONE_COUNT);
    CANONICAL_BONES.forEach((name, index) => expect(BONE_INDEX[name]).toBe(index));
  });

  it('must have a parent map that is a tree with one root, parents before children', () => {
    const roots = CANONICAL_BONES.filter((name) => BONE_PARENT_NAME[name] === null);
    expect(roots).toEqual(['hips']);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      // Parents before children is what lets forward kinematics run in one pass; it also rules out cycles.
      if (bone === 0) {
        expect(BONE_PARENT[bone]).toBe(-1);
      } else {
        expect(BONE_PARENT[bone]).toBeGreaterThanOrEqual(0);
        expect(BONE_PARENT[bone]).toBeLessThan(bone);
      }
    }
    // Every bone reaches the root by following parents, within BONE_COUNT steps.
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      let current = bone;
      let steps = 0;
      while (BONE_PARENT[current] >= 0 && steps <= BONE_COUNT) {
        current = BONE_PARENT[current];
        steps++;
      }
      expect(current).toBe(0);
      expect(steps).toBeLessThanOrEqual(BONE_COUNT);
    }
  });

  it('must have BONE_PARENT agree with BONE_PARENT_NAME', () => {
    expect(Object.keys(BONE_PARENT_NAME).sort()).toEqual([...CANONICAL_BONES].sort());
    CANONICAL_BONES.forEach((name, index) => {
      const parent = BONE_PARENT_NAME[name];
      expect(BONE_PARENT[index]).toBe(parent === null ? -1 : BONE_INDEX[parent]);
    });
  });

  it('must pair every left bone with its right bone and map centre bones to themselves', () => {
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const name = CANONICAL_BONES[bone];
      const mirror = CANONICAL_BONES[BONE_MIRROR[bone]];
      expect(BONE_MIRROR[BONE_MIRROR[bone]]).toBe(bone);
      if (name.startsWith('left')) expect(mirror).toBe('right' + name.slice(4));
      else if (name.startsWith('right')) expect(mirror).toBe('left' + name.slice(5));
      else expect(mirror).toBe(name);
      // A mirrored bone hangs from the mirrored parent.
      const parent = BONE_PARENT[bone];
      if (parent >= 0) expect(BONE_PARENT[BONE_MIRROR[bone]]).toBe(BONE_MIRROR[parent]);
    }
  });

  it('must have rest offsets and end sites that mirror in x', () => {
    for (const table of [REST_OFFSETS, REST_END_SITES]) {
      expect(table.length).toBe(BONE_COUNT * 3);
      for (let bone = 0; bone < BONE_COUNT; bone++) {
        const mirror = BONE_MIRROR[bone];
        expect(table[mirror * 3]).toBeCloseTo(-table[bone * 3], 7);
        expect(table[mirror * 3 + 1]).toBeCloseTo(table[bone * 3 + 1], 7);
        expect(table[mirror * 3 + 2]).toBeCloseTo(table[bone * 3 + 2], 7);
        // Centre-line bones sit on the plane x = 0.
        if (mirror === bone) expect(table[bone * 3]).toBe(0);
      }
    }
  });

  it('must have a zero root offset and end sites that point at the one child of single-child bones', () => {
    expect([REST_OFFSETS[0], REST_OFFSETS[1], REST_OFFSETS[2]]).toEqual([0, 0, 0]);
    expect(REST_ROOT_POSITION[1]).toBeGreaterThan(0.5);
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      const children = [...BONE_PARENT.keys()].filter((child) => BONE_PARENT[child] === bone);
      if (children.length !== 1) continue;
      const child = children[0];
      for (let axis = 0; axis < 3; axis++) expect(REST_END_SITES[bone * 3 + axis]).toBeCloseTo(REST_OFFSETS[child * 3 + axis], 7);
    }
  });

  it('must put the arms along ±x and the legs straight down in the rest pose', () => {
    for (const name of ['leftUpperArm', 'leftLowerArm', 'leftHand'] as const) {
      const bone = BONE_INDEX[name];
      expect(REST_END_SITES[bone * 3]).toBeGreaterThan(0);
      expect(REST_END_SITES[bone * 3 + 1]).toBe(0);
      expect(REST_END_SITES[bone * 3 + 2]).toBe(0);
    }
    for (const name of ['leftUpperLeg', 'leftLowerLeg'] as const) {
      const bone = BONE_INDEX[name];
      expect(REST_END_SITES[bone * 3]).toBe(0);
      expect(REST_END_SITES[bone * 3 + 1]).toBeLessThan(0);
      expect(REST_END_SITES[bone * 3 + 2]).toBe(0);
    }
  });
});
