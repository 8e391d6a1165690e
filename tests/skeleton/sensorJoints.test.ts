import { describe, expect, it } from 'vitest';
import {
  LOWER_BODY_JOINTS,
  PRIVACY_JOINTS,
  PRIVACY_KEEP,
  SENSOR_INDEX,
  SENSOR_JOINT_COUNT,
  SENSOR_JOINTS,
  SENSOR_JOINTS_WITHOUT_ORIENTATION,
  SENSOR_PARENT,
  SENSOR_PARENT_NAME,
} from '../../src/skeleton/sensorJoints';

describe('sensorJoints', () => {
  it('must list the 15 NiTE2 joints in NiTE2 order', () => {
    expect(SENSOR_JOINT_COUNT).toBe(15);
    expect(SENSOR_JOINTS.slice(0, 4)).toEqual(['head', 'neck', 'leftShoulder', 'rightShoulder']);
    expect(SENSOR_JOINTS[8]).toBe('torso');
    expect(SENSOR_JOINTS[14]).toBe('rightFoot');
    SENSOR_JOINTS.forEach((name, index) => expect(SENSOR_INDEX[name]).toBe(index));
  });

  it('must have a parent map that is a tree rooted at the torso', () => {
    const roots = SENSOR_JOINTS.filter((name) => SENSOR_PARENT_NAME[name] === null);
    expect(roots).toEqual(['torso']);
    SENSOR_JOINTS.forEach((name, index) => {
      const parent = SENSOR_PARENT_NAME[name];
      expect(SENSOR_PARENT[index]).toBe(parent === null ? -1 : SENSOR_INDEX[parent]);
      // Following parents reaches the torso without revisiting a joint (no cycles).
      const seen = new Set<number>([index]);
      let current = index;
      while (SENSOR_PARENT[current] >= 0) {
        current = SENSOR_PARENT[current];
        expect(seen.has(current)).toBe(false);
        seen.add(current);
      }
      expect(current).toBe(SENSOR_INDEX.torso);
    });
  });

  it('must keep exactly the 8 joints of the privacy spec', () => {
    // skeleton-recording spec, "Privacy mode": head, neck, shoulders, elbows and hands are sent.
    expect([...PRIVACY_JOINTS].sort()).toEqual(['head', 'leftElbow', 'leftHand', 'leftShoulder', 'neck', 'rightElbow', 'rightHand', 'rightShoulder']);
    SENSOR_JOINTS.forEach((name, index) => expect(PRIVACY_KEEP[index]).toBe(PRIVACY_JOINTS.includes(name) ? 1 : 0));
    expect(PRIVACY_KEEP.reduce((sum, keep) => sum + keep, 0)).toBe(8);
  });

  it('must make the lower body exactly the joints privacy mode removes', () => {
    const removed = SENSOR_JOINTS.filter((name) => !PRIVACY_JOINTS.includes(name));
    expect([...LOWER_BODY_JOINTS].sort()).toEqual([...removed].sort());
  });

  it('must name hands and feet as the joints without orientation', () => {
    expect([...SENSOR_JOINTS_WITHOUT_ORIENTATION].sort()).toEqual(['leftFoot', 'leftHand', 'rightFoot', 'rightHand']);
  });
});
