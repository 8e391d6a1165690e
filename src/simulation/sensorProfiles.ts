import type { CanonicalBoneName } from '../skeleton/canonicalSkeleton';
import { SENSOR_JOINTS, type SensorJointName } from '../skeleton/sensorJoints';
import { SENSOR_JOINT_SITES } from '../skeleton/sensorMapping';

/**
 * Sensor profiles of the simulator: how each tracker the project meets defines the 15 joints of
 * the recording format, what its confidences look like and whether it reports orientations
 * (../shared/notes/sensor-profiles.md; docs/sensor-profiles.md has the tables in words).
 *
 * Every joint is placed on the posed mocap skeleton (the canonical bones, each imported from
 * the CMU joint named in src/motion/cmuSkeletonMap.ts), so a profile moves joints only where
 * its tracker's definition differs from NiTE2's, e.g. Kinect v1's neck at the shoulder centre
 * above the neck joint and its torso low on the spine. The recording's joint order, units and
 * axes stay those of skeleton-recording v1 whatever the profile: a source adapter converts the
 * SDK's axes (Kinect's mirrored x, Azure's y down) before a frame is written, so the profiles
 * do not model axes.
 */
export const SENSOR_PROFILE_NAMES = ['nite2', 'kinect1', 'kinect2', 'azure', 'webcam'] as const;

export type SensorProfileName = (typeof SENSOR_PROFILE_NAMES)[number];

/** The profile of recordings that name none (and of every recording made before profiles existed). */
export const DEFAULT_SENSOR_PROFILE: SensorProfileName = 'nite2';

/**
 * A point on the posed skeleton: the joint of `bone`, moved `along` of the way to the joint of
 * `toward` (a child bone; 'end' is the bone's own end site, e.g. the finger tips of a hand, the
 * top of the head), plus `offset` (metres in the bone's rest frame, scaled with the person).
 * `along` may exceed 1 (extrapolation past the child, e.g. Kinect v1's hips outside the hip
 * joints).
 */
export interface SkeletonPoint {
  readonly bone: CanonicalBoneName;
  readonly toward?: CanonicalBoneName | 'end';
  readonly along?: number;
  readonly offset?: readonly [number, number, number];
}

/** Where one of the 15 joints sits for a profile, and which bone's orientation it reports. */
export interface ProfileJointSite {
  /** The tracker's own joint(s) this stands for (documentation and tests). */
  readonly trackerJoint: string;
  /** The joint is the mean of these points (one point for most joints). */
  readonly points: readonly SkeletonPoint[];
  /** Canonical bone whose world orientation the joint reports, or null (hands, feet, webcam). */
  readonly orientationBone: CanonicalBoneName | null;
}

/**
 * Position confidence (pc) of a profile. The failures of the simulator work in NiTE2's three
 * states (tracked pc 1, inferred pc 0.5, lost pc 0); a profile says what its tracker reports in
 * each of them.
 *  - 'states': a fixed value per state (NiTE2; Kinect Tracked / Inferred / NotTracked; Azure
 *    MEDIUM / LOW / NONE, as the source adapters map them).
 *  - 'visibility': MediaPipe's per-landmark visibility, a continuous value: a tracked joint
 *    reports 1 − (1 − base)·exp(spread·x) with x a unit AR(1) process per joint (time constant
 *    correlationSeconds), an inferred one `inferredFactor` times that, a lost one 0.
 */
export type ConfidenceModel =
  | {
      readonly kind: 'states';
      /** The tracker's names of the three states (documentation). */
      readonly names: readonly [tracked: string, inferred: string, lost: string];
      readonly tracked: number;
      readonly inferred: number;
      readonly lost: number;
    }
  | {
      readonly kind: 'visibility';
      /** Mean visibility of a visible joint, per joint (NiTE2 order). */
      readonly base: Readonly<Record<SensorJointName, number>>;
      /** Spread of the log of (1 − visibility). */
      readonly spread: number;
      readonly correlationSeconds: number;
      readonly inferredFactor: number;
    };

export interface SensorProfile {
  readonly name: SensorProfileName;
  /** The tracker in words, for the recording header's `source`. */
  readonly tracker: string;
  readonly sites: Readonly<Record<SensorJointName, ProfileJointSite>>;
  readonly confidence: ConfidenceModel;
  /** False for trackers without joint orientations: every joint is written with qc = 0 and the identity quaternion. */
  readonly orientations: boolean;
}

const at = (bone: CanonicalBoneName, toward?: CanonicalBoneName | 'end', along?: number): SkeletonPoint => ({ bone, toward, along });
const site = (trackerJoint: string, points: readonly SkeletonPoint[], orientationBone: CanonicalBoneName | null): ProfileJointSite => ({ trackerJoint, points, orientationBone });

/** NiTE2: the sites the rest of the project uses (src/skeleton/sensorMapping.ts), unchanged. */
const NITE2_SITES = Object.fromEntries(
  SENSOR_JOINTS.map((name) => {
    const { bone, offset, orientationBone } = SENSOR_JOINT_SITES[name];
    return [name, site(`JOINT_${name.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase()}`, [{ bone, offset }], orientationBone)];
  }),
) as Record<SensorJointName, ProfileJointSite>;

type LimbJoint = 'leftShoulder' | 'rightShoulder' | 'leftElbow' | 'rightElbow' | 'leftKnee' | 'rightKnee';
const LIMB_BONES: Readonly<Record<LimbJoint, CanonicalBoneName>> = {
  leftShoulder: 'leftUpperArm',
  rightShoulder: 'rightUpperArm',
  leftElbow: 'leftLowerArm',
  rightElbow: 'rightLowerArm',
  leftKnee: 'leftLowerLeg',
  rightKnee: 'rightLowerLeg',
};

/**
 * Shoulders, elbows and knees at the mocap skeleton's joints (every tracker puts them at the
 * joint centre), under the tracker's names; each reports the bone that starts there, or none.
 */
function limbSites(names: Readonly<Record<LimbJoint, string>>, orientations: boolean): Record<LimbJoint, ProfileJointSite> {
  const sites = {} as Record<LimbJoint, ProfileJointSite>;
  for (const joint of Object.keys(LIMB_BONES) as LimbJoint[]) sites[joint] = site(names[joint], [at(LIMB_BONES[joint])], orientations ? LIMB_BONES[joint] : null);
  return sites;
}

const KINECT_LIMB_NAMES = { leftShoulder: 'ShoulderLeft', rightShoulder: 'ShoulderRight', leftElbow: 'ElbowLeft', rightElbow: 'ElbowRight', leftKnee: 'KneeLeft', rightKnee: 'KneeRight' } as const;

/** Tracked / inferred / not tracked, as NiTE2 and the Kinect adapters report them. */
const THREE_STATES = { tracked: 1, inferred: 0.5, lost: 0 } as const;

export const SENSOR_PROFILES: Readonly<Record<SensorProfileName, SensorProfile>> = Object.freeze({
  nite2: {
    name: 'nite2',
    tracker: 'Kinect/NiTE2',
    sites: NITE2_SITES,
    confidence: { kind: 'states', names: ['1 (tracked)', '0.5 (inferred)', '0 (not tracked)'], ...THREE_STATES },
    orientations: true,
  },
  kinect1: {
    name: 'kinect1',
    tracker: 'Kinect for Windows SDK v1',
    sites: {
      head: site('Head', [{ bone: 'head', offset: [0, 0.09, 0] }], 'head'),
      // ShoulderCenter sits above the top of the sternum: 30 % up the neck, higher than NiTE2's neck.
      neck: site('ShoulderCenter', [at('neck', 'head', 0.3)], 'neck'),
      ...limbSites(KINECT_LIMB_NAMES, true),
      // HandLeft is the middle of the palm, about 7 cm past the wrist (40 % of the hand).
      leftHand: site('HandLeft', [at('leftHand', 'end', 0.4)], null),
      rightHand: site('HandRight', [at('rightHand', 'end', 0.4)], null),
      // Spine is low on the back, at the start of the lowest spine bone (canonical spine, from CMU LowerBack), 12 cm below NiTE2's torso.
      torso: site('Spine', [at('spine')], 'spine'),
      // HipLeft/Right sit outside and below the hip joint centres: 25 % past them from the pelvis centre.
      leftHip: site('HipLeft', [at('hips', 'leftUpperLeg', 1.25)], 'leftUpperLeg'),
      rightHip: site('HipRight', [at('hips', 'rightUpperLeg', 1.25)], 'rightUpperLeg'),
      // FootLeft is on the top of the foot, halfway from the ankle to the ball of the foot.
      leftFoot: site('FootLeft', [at('leftFoot', 'leftToes', 0.5)], null),
      rightFoot: site('FootRight', [at('rightFoot', 'rightToes', 0.5)], null),
    },
    confidence: { kind: 'states', names: ['Tracked', 'Inferred', 'NotTracked'], ...THREE_STATES },
    orientations: true,
  },
  kinect2: {
    name: 'kinect2',
    tracker: 'Kinect for Windows SDK 2.0',
    sites: {
      head: site('Head', [{ bone: 'head', offset: [0, 0.09, 0] }], 'head'),
      // SpineShoulder is on the shoulder line, between the shoulders: 80 % up the upper chest, below the neck joint.
      neck: site('SpineShoulder', [at('upperChest', 'neck', 0.8)], 'neck'),
      ...limbSites(KINECT_LIMB_NAMES, true),
      // HandLeft is the middle of the palm, about 8 cm past the wrist.
      leftHand: site('HandLeft', [at('leftHand', 'end', 0.45)], null),
      rightHand: site('HandRight', [at('rightHand', 'end', 0.45)], null),
      // SpineMid is halfway between SpineBase (the pelvis centre) and SpineShoulder.
      torso: site('SpineMid', [at('hips'), at('upperChest', 'neck', 0.8)], 'chest'),
      leftHip: site('HipLeft', [at('leftUpperLeg')], 'leftUpperLeg'),
      rightHip: site('HipRight', [at('rightUpperLeg')], 'rightUpperLeg'),
      leftFoot: site('AnkleLeft', [at('leftFoot')], null),
      rightFoot: site('AnkleRight', [at('rightFoot')], null),
    },
    confidence: { kind: 'states', names: ['Tracked', 'Inferred', 'NotTracked'], ...THREE_STATES },
    orientations: true,
  },
  azure: {
    name: 'azure',
    tracker: 'Azure Kinect Body Tracking',
    sites: {
      // HEAD is near the middle of the skull at ear height, 8 cm above the top of the neck.
      head: site('HEAD', [at('head', 'end', 0.4)], 'head'),
      // NECK is halfway up the neck, above NiTE2's neck at its base.
      neck: site('NECK', [at('neck', 'head', 0.5)], 'neck'),
      ...limbSites({ leftShoulder: 'SHOULDER_LEFT', rightShoulder: 'SHOULDER_RIGHT', leftElbow: 'ELBOW_LEFT', rightElbow: 'ELBOW_RIGHT', leftKnee: 'KNEE_LEFT', rightKnee: 'KNEE_RIGHT' }, true),
      // HAND is at the knuckles' side of the palm, halfway from the wrist to the finger tips.
      leftHand: site('HAND_LEFT', [at('leftHand', 'end', 0.5)], null),
      rightHand: site('HAND_RIGHT', [at('rightHand', 'end', 0.5)], null),
      // SPINE_NAVEL is at the navel, halfway up the lowest spine bone.
      torso: site('SPINE_NAVEL', [at('spine', 'chest', 0.5)], 'spine'),
      leftHip: site('HIP_LEFT', [at('leftUpperLeg')], 'leftUpperLeg'),
      rightHip: site('HIP_RIGHT', [at('rightUpperLeg')], 'rightUpperLeg'),
      leftFoot: site('ANKLE_LEFT', [at('leftFoot')], null),
      rightFoot: site('ANKLE_RIGHT', [at('rightFoot')], null),
    },
    confidence: { kind: 'states', names: ['MEDIUM', 'LOW', 'NONE'], ...THREE_STATES },
    orientations: true,
  },
  webcam: {
    name: 'webcam',
    tracker: 'webcam MediaPipe Pose',
    sites: {
      // The middle of the two ears (landmarks 7, 8): the centre of the head, 7 cm above the top of the neck.
      head: site('mid-ears (7, 8)', [{ bone: 'head', offset: [0, 0.07, 0] }], null),
      neck: site('mid-shoulders (11, 12)', [at('leftUpperArm'), at('rightUpperArm')], null),
      ...limbSites({ leftShoulder: 'left shoulder (11)', rightShoulder: 'right shoulder (12)', leftElbow: 'left elbow (13)', rightElbow: 'right elbow (14)', leftKnee: 'left knee (25)', rightKnee: 'right knee (26)' }, false),
      // The wrist landmark: MediaPipe Pose has no palm point.
      leftHand: site('left wrist (15)', [at('leftHand')], null),
      rightHand: site('right wrist (16)', [at('rightHand')], null),
      // Halfway between mid-shoulders and mid-hips.
      torso: site('mid-shoulders and mid-hips (11, 12, 23, 24)', [at('leftUpperArm'), at('rightUpperArm'), at('leftUpperLeg'), at('rightUpperLeg')], null),
      leftHip: site('left hip (23)', [at('leftUpperLeg')], null),
      rightHip: site('right hip (24)', [at('rightUpperLeg')], null),
      leftFoot: site('left ankle (27)', [at('leftFoot')], null),
      rightFoot: site('right ankle (28)', [at('rightFoot')], null),
    },
    confidence: {
      kind: 'visibility',
      // A person in full view: the face and trunk landmarks are the surest, wrists and ankles the least sure.
      base: {
        head: 0.998,
        neck: 0.997,
        leftShoulder: 0.997,
        rightShoulder: 0.997,
        leftElbow: 0.98,
        rightElbow: 0.98,
        leftHand: 0.95,
        rightHand: 0.95,
        torso: 0.995,
        leftHip: 0.99,
        rightHip: 0.99,
        leftKnee: 0.97,
        rightKnee: 0.97,
        leftFoot: 0.93,
        rightFoot: 0.93,
      },
      spread: 0.5,
      correlationSeconds: 0.5,
      inferredFactor: 0.4,
    },
    orientations: false,
  },
});

/** Type guard for profile names given as text (CLI). */
export function isSensorProfileName(name: string): name is SensorProfileName {
  return (SENSOR_PROFILE_NAMES as readonly string[]).includes(name);
}
