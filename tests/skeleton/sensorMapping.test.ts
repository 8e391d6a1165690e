import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, BONE_MIRROR, CANONICAL_BONES } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINTS, SENSOR_JOINTS_WITHOUT_ORIENTATION, type SensorJointName } from '../../src/skeleton/sensorJoints';
import {
  NEVER_SENSED_BONES,
  SENSABLE_BONE,
  SENSED_BONES,
  SENSOR_JOINT_SITES,
  SENSOR_ORIENTATION_BONE,
  SENSOR_SITE_BONE,
  SENSOR_SITE_OFFSETS,
} from '../../src/skeleton/sensorMapping';

/** The sensor joint on the other side of the body (itself on the centre line). */
function mirrorJoint(name: SensorJointName): SensorJointName {
  if (name.startsWith('left')) return ('right' + name.slice(4)) as SensorJointName;
  if (name.startsWith('right')) return ('left' + name.slice(5)) as SensorJointName;
  return name;
}

describe('sensorMapping', () => {
  it('must attach every sensor joint to a canonical bone', () => {
    expect(Object.keys(SENSOR_JOINT_SITES).sort()).toEqual([...SENSOR_JOINTS].sort());
    SENSOR_JOINTS.forEach((name, joint) => {
      const site = SENSOR_JOINT_SITES[name];
      expect(CANONICAL_BONES).toContain(site.bone);
      expect(SENSOR_SITE_BONE[joint]).toBe(BONE_INDEX[site.bone]);
      for (let axis = 0; axis < 3; axis++) expect(SENSOR_SITE_OFFSETS[joint * 3 + axis]).toBeCloseTo(site.offset[axis], 7);
    });
  });

  it('must report an orientation bone for every joint except hands and feet', () => {
    SENSOR_JOINTS.forEach((name, joint) => {
      const bone = SENSOR_ORIENTATION_BONE[joint];
      if (SENSOR_JOINTS_WITHOUT_ORIENTATION.includes(name)) expect(bone).toBe(-1);
      else expect(bone).toBe(BONE_INDEX[SENSOR_JOINT_SITES[name].orientationBone!]);
    });
  });

  it('must place left and right joints on mirrored bones with mirrored offsets', () => {
    for (const name of SENSOR_JOINTS) {
      const mirror = SENSOR_INDEX[mirrorJoint(name)];
      const joint = SENSOR_INDEX[name];
      expect(SENSOR_SITE_BONE[mirror]).toBe(BONE_MIRROR[SENSOR_SITE_BONE[joint]]);
      expect(SENSOR_SITE_OFFSETS[mirror * 3]).toBeCloseTo(-SENSOR_SITE_OFFSETS[joint * 3], 7);
      expect(SENSOR_SITE_OFFSETS[mirror * 3 + 1]).toBeCloseTo(SENSOR_SITE_OFFSETS[joint * 3 + 1], 7);
      expect(SENSOR_SITE_OFFSETS[mirror * 3 + 2]).toBeCloseTo(SENSOR_SITE_OFFSETS[joint * 3 + 2], 7);
    }
  });

  it('must split the canonical bones into sensed and never-sensed ones', () => {
    const sensed = SENSED_BONES.map((entry) => entry.bone);
    expect(new Set(sensed).size).toBe(sensed.length);
    expect([...sensed, ...NEVER_SENSED_BONES].sort()).toEqual([...CANONICAL_BONES].sort());
    expect(sensed.length + NEVER_SENSED_BONES.length).toBe(BONE_COUNT);
    for (const entry of SENSED_BONES) {
      expect(SENSOR_JOINTS).toContain(entry.from);
      expect(SENSOR_JOINTS).toContain(entry.to);
      expect(entry.from).not.toBe(entry.to);
    }
    // Feet have no orientation and no joint beyond them (toes): their bones and the toes can
    // never come from the sensor. Hands continue their forearms (the wrist is not measured).
    for (const bone of ['leftFoot', 'rightFoot', 'leftToes', 'rightToes'] as const) expect(NEVER_SENSED_BONES).toContain(bone);
    for (const bone of ['leftHand', 'rightHand'] as const) expect(sensed).toContain(bone);
  });

  it('must mark as sensable exactly the bones SENSED_BONES lists', () => {
    for (let bone = 0; bone < BONE_COUNT; bone++) {
      expect(SENSABLE_BONE[bone]).toBe(SENSED_BONES.some((entry) => BONE_INDEX[entry.bone] === bone) ? 1 : 0);
    }
    expect(SENSABLE_BONE[BONE_INDEX.leftUpperArm]).toBe(1);
    expect(SENSABLE_BONE[BONE_INDEX.leftToes]).toBe(0);
  });
});
