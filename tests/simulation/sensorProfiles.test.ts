import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { BONE_COUNT, BONE_INDEX, REST_END_SITES, REST_OFFSETS } from '../../src/skeleton/canonicalSkeleton';
import { SENSOR_INDEX, SENSOR_JOINTS, SENSOR_JOINT_COUNT, type SensorJointName } from '../../src/skeleton/sensorJoints';
import type { PlacedClip } from '../../src/simulation/placement';
import { DEFAULT_SENSOR_PROFILE, SENSOR_PROFILE_NAMES, SENSOR_PROFILES, type SensorProfileName } from '../../src/simulation/sensorProfiles';
import { computeTruthPoses } from '../../src/simulation/truthPoses';

/** Distance of the simulated person from the sensor in the hand-made poses, mm. */
const DISTANCE_MM = 2500;

/**
 * One frame of the canonical (mocap) skeleton with its own proportions, hips at 1 m above the
 * sensor's origin height and DISTANCE_MM away, every bone at rest (the T-pose) except the
 * hips, turned by `hipsTurnDegrees` about the vertical (the person's left turns away).
 */
function placedPose(hipsTurnDegrees = 0): PlacedClip {
  const rotations = new Float32Array(BONE_COUNT * 4);
  for (let bone = 0; bone < BONE_COUNT; bone++) rotations[bone * 4 + 3] = 1;
  new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), (hipsTurnDegrees * Math.PI) / 180).toArray(rotations as unknown as number[], BONE_INDEX.hips * 4);
  return {
    frames: 1,
    fps: 30,
    rootPositions: Float64Array.from([0, 1, -DISTANCE_MM / 1000]),
    rotations,
    offsets: REST_OFFSETS.slice(),
    endSites: REST_END_SITES.slice(),
    siteScale: 1,
    removedHeading: 0,
  };
}

function joints(profile: SensorProfileName, hipsTurnDegrees = 0): Record<SensorJointName, number[]> {
  const { positions } = computeTruthPoses(placedPose(hipsTurnDegrees), SENSOR_PROFILES[profile]);
  return Object.fromEntries(SENSOR_JOINTS.map((name, j) => [name, Array.from(positions.subarray(j * 3, j * 3 + 3))])) as Record<SensorJointName, number[]>;
}

/**
 * Where each profile puts the left-side and centre joints in the T-pose, sensor space mm, worked
 * out by hand from REST_OFFSETS (hips 1000, lowest spine bone 1100, chest 1220, upper chest 1340, neck
 * 1460, head 1560 mm high; shoulders at x 180, elbows 460, wrists 710, finger tips 890; hip
 * joints x 90 at 920, knees 500, ankles 80; ball of the foot 60 mm lower and 130 mm forward).
 * The person faces the sensor, so forward is −z.
 */
const T_POSE: Readonly<Record<SensorProfileName, Partial<Record<SensorJointName, [number, number, number]>>>> = {
  nite2: {
    head: [0, 1650, 2500],
    neck: [0, 1460, 2500],
    leftHand: [760, 1440, 2500],
    torso: [0, 1220, 2500],
    leftHip: [90, 920, 2500],
    leftFoot: [90, 80, 2500],
  },
  kinect1: {
    head: [0, 1650, 2500],
    // ShoulderCenter 30 % up the neck; Spine at the start of the lowest spine bone.
    neck: [0, 1490, 2500],
    torso: [0, 1100, 2500],
    // 40 % of the 180 mm hand past the wrist.
    leftHand: [782, 1440, 2500],
    // 1.25 × the pelvis vector (90, −80): wider and lower.
    leftHip: [112.5, 900, 2500],
    // Halfway from the ankle to the ball of the foot.
    leftFoot: [90, 50, 2435],
  },
  kinect2: {
    // SpineShoulder 80 % up the upper chest; SpineMid halfway between it and the pelvis.
    neck: [0, 1436, 2500],
    torso: [0, 1218, 2500],
    leftHand: [791, 1440, 2500],
    leftHip: [90, 920, 2500],
    leftFoot: [90, 80, 2500],
  },
  azure: {
    head: [0, 1640, 2500],
    neck: [0, 1510, 2500],
    leftHand: [800, 1440, 2500],
    // SPINE_NAVEL halfway up the lowest spine bone.
    torso: [0, 1160, 2500],
    leftFoot: [90, 80, 2500],
  },
  webcam: {
    head: [0, 1630, 2500],
    // Mid-shoulders; the torso halfway between mid-shoulders and mid-hips.
    neck: [0, 1440, 2500],
    torso: [0, 1180, 2500],
    leftHand: [710, 1440, 2500],
    leftHip: [90, 920, 2500],
    leftFoot: [90, 80, 2500],
  },
};

function expectNear(actual: number[], expected: readonly number[], what: string): void {
  for (let axis = 0; axis < 3; axis++) expect(actual[axis], `${what} axis ${axis}`).toBeCloseTo(expected[axis], 1);
}

describe('SENSOR_PROFILES', () => {
  it('must define every one of the 15 joints for every profile, with NiTE2 the default', () => {
    expect(DEFAULT_SENSOR_PROFILE).toBe('nite2');
    expect([...SENSOR_PROFILE_NAMES]).toEqual(['nite2', 'kinect1', 'kinect2', 'azure', 'webcam']);
    for (const name of SENSOR_PROFILE_NAMES) {
      const profile = SENSOR_PROFILES[name];
      expect(profile.name).toBe(name);
      expect(Object.keys(profile.sites).sort()).toEqual([...SENSOR_JOINTS].sort());
      for (const joint of SENSOR_JOINTS) expect(profile.sites[joint].points.length, `${name}.${joint}`).toBeGreaterThan(0);
    }
  });

  it('must say which tracker joint each site stands for', () => {
    expect(SENSOR_PROFILES.kinect1.sites.neck.trackerJoint).toBe('ShoulderCenter');
    expect(SENSOR_PROFILES.kinect1.sites.torso.trackerJoint).toBe('Spine');
    expect(SENSOR_PROFILES.kinect2.sites.neck.trackerJoint).toBe('SpineShoulder');
    expect(SENSOR_PROFILES.kinect2.sites.torso.trackerJoint).toBe('SpineMid');
    expect(SENSOR_PROFILES.azure.sites.torso.trackerJoint).toBe('SPINE_NAVEL');
    expect(SENSOR_PROFILES.webcam.sites.leftHand.trackerJoint).toContain('wrist');
  });

  it('must report orientations for every tracker but the webcam, never for hands and feet', () => {
    for (const name of SENSOR_PROFILE_NAMES) {
      const profile = SENSOR_PROFILES[name];
      expect(profile.orientations).toBe(name !== 'webcam');
      for (const joint of ['leftHand', 'rightHand', 'leftFoot', 'rightFoot'] as const) expect(profile.sites[joint].orientationBone).toBeNull();
    }
  });
});

describe('computeTruthPoses with a sensor profile', () => {
  for (const name of SENSOR_PROFILE_NAMES) {
    it(`must place the ${name} joints on the mocap skeleton as documented`, () => {
      const placed = joints(name);
      for (const [joint, expected] of Object.entries(T_POSE[name])) expectNear(placed[joint as SensorJointName], expected, `${name}.${joint}`);
      // Left and right are mirror images in the T-pose.
      for (const [left, right] of [['leftHand', 'rightHand'], ['leftHip', 'rightHip'], ['leftFoot', 'rightFoot'], ['leftShoulder', 'rightShoulder']] as const) {
        expectNear(placed[right], [-placed[left][0], placed[left][1], placed[left][2]], `${name}.${right}`);
      }
      // Shoulders, elbows and knees are the mocap joints for every tracker.
      expectNear(placed.leftShoulder, [180, 1440, 2500], `${name}.leftShoulder`);
      expectNear(placed.leftElbow, [460, 1440, 2500], `${name}.leftElbow`);
      expectNear(placed.leftKnee, [90, 500, 2500], `${name}.leftKnee`);
    });
  }

  it('must give NiTE2 exactly the sites the rest of the project uses', () => {
    const placed = placedPose(35);
    const withProfile = computeTruthPoses(placed, SENSOR_PROFILES.nite2).positions;
    const withDefault = computeTruthPoses(placed).positions;
    expect(Array.from(withProfile)).toEqual(Array.from(withDefault));
  });

  it('must move the points with the bones they are on (hips turned 90°, left side away from the sensor)', () => {
    const kinect1 = joints('kinect1', 90);
    // The pelvis vector (90, −80, 0) mm turns to (0, −80, −90) canonical: 1.25 × that, away from the sensor.
    expectNear(kinect1.leftHip, [0, 900, 2500 + 112.5], 'kinect1.leftHip');
    // Ankle at (0, 80, −90) canonical; the ball of the foot (0, −60, 130) turns to (130, −60, 0): halfway.
    expectNear(kinect1.leftFoot, [65, 50, 2590], 'kinect1.leftFoot');
    const webcam = joints('webcam', 90);
    expectNear(webcam.neck, [0, 1440, 2500], 'webcam.neck');
    expectNear(webcam.leftHand, [0, 1440, 2500 + 710], 'webcam.leftHand');
  });

  it('must give Kinect v1 a longer neck–torso distance and wider hips than NiTE2', () => {
    const nite2 = joints('nite2');
    const kinect1 = joints('kinect1');
    const span = (placed: Record<SensorJointName, number[]>, a: SensorJointName, b: SensorJointName): number => Math.hypot(...placed[a].map((value, axis) => value - placed[b][axis]));
    expect(span(kinect1, 'neck', 'torso')).toBeCloseTo(390, 1);
    expect(span(nite2, 'neck', 'torso')).toBeCloseTo(240, 1);
    expect(span(kinect1, 'leftHip', 'rightHip')).toBeCloseTo(225, 1);
    expect(span(nite2, 'leftHip', 'rightHip')).toBeCloseTo(180, 1);
  });

  it('must write identity orientations for a profile without them', () => {
    const { orientations } = computeTruthPoses(placedPose(40), SENSOR_PROFILES.webcam);
    for (let j = 0; j < SENSOR_JOINT_COUNT; j++) expect(Array.from(orientations.subarray(j * 4, j * 4 + 4))).toEqual([0, 0, 0, 1]);
    const nite2 = computeTruthPoses(placedPose(40), SENSOR_PROFILES.nite2).orientations;
    expect(Math.abs(nite2[SENSOR_INDEX.torso * 4 + 1])).toBeGreaterThan(0.3);
  });
});
