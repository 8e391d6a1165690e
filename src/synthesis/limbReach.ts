import { Quaternion, Vector3 } from 'three';
import { BONE_INDEX, BONE_PARENT } from '../skeleton/canonicalSkeleton';
import { forwardKinematics } from '../skeleton/forwardKinematics';
import { SENSOR_SITE_OFFSETS } from '../skeleton/sensorMapping';
import { SENSOR_INDEX } from '../skeleton/sensorJoints';
import { solveTwoBoneIk } from './twoBoneIk';

/**
 * A limb whose middle joint is unreliable but whose root and end joints are reliable (an elbow
 * or knee the tracker put wrong, with the shoulder and hand, or hip and foot, right): its upper
 * and lower bones come from the segment, and two-bone IK then turns them so the end lands on the
 * sensed end, the segment's bend side kept as the swivel. The end bone keeps its world
 * orientation. The IK blends in and out over BLEND_SECONDS (smoothstep), so the limb does not
 * jump when the condition starts or ends. Positions canonical metres; no allocation per frame.
 */
export const BLEND_SECONDS = 0.2;

interface Limb {
  readonly root: number;
  readonly middle: number;
  readonly end: number;
  readonly upperBone: number;
  readonly lowerBone: number;
  readonly endBone: number;
}

const J = SENSOR_INDEX;
const B = BONE_INDEX;
const LIMBS: readonly Limb[] = [
  { root: J.leftShoulder, middle: J.leftElbow, end: J.leftHand, upperBone: B.leftUpperArm, lowerBone: B.leftLowerArm, endBone: B.leftHand },
  { root: J.rightShoulder, middle: J.rightElbow, end: J.rightHand, upperBone: B.rightUpperArm, lowerBone: B.rightLowerArm, endBone: B.rightHand },
  { root: J.leftHip, middle: J.leftKnee, end: J.leftFoot, upperBone: B.leftUpperLeg, lowerBone: B.leftLowerLeg, endBone: B.leftFoot },
  { root: J.rightHip, middle: J.rightKnee, end: J.rightFoot, upperBone: B.rightUpperLeg, lowerBone: B.rightLowerLeg, endBone: B.rightFoot },
];

const rootJoint = new Vector3();
const middleJoint = new Vector3();
const endJoint = new Vector3();
const goal = new Vector3();
const site = new Vector3();
const endWorld = new Quaternion();
const parentWorld = new Quaternion();
const upperWorld = new Quaternion();
const lowerWorld = new Quaternion();
const upperCorrection = new Quaternion();
const lowerCorrection = new Quaternion();
const local = new Quaternion();

function smoothstep(x: number): number {
  return x * x * (3 - 2 * x);
}

export class LimbReach {
  /** [4] blend weight per limb (left arm, right arm, left leg, right leg), 0..1. */
  readonly weights = new Float32Array(LIMBS.length);
  private readonly world: Float32Array;

  constructor(boneCount: number) {
    this.world = new Float32Array(boneCount * 4);
  }

  reset(): void {
    this.weights.fill(0);
  }

  /**
   * Adjusts `rotations` (local [B×4]) in place and recomputes `positions` ([B×3] world) for the
   * limbs that qualify. `reliable` [15]; `sensedJoints` [15×3] canonical metres (the reliable
   * joints as the pose uses them); `siteScale` scales the sensor sites (the person's size).
   */
  apply(reliable: Uint8Array, sensedJoints: Float32Array, rotations: Float32Array, rootPosition: ArrayLike<number>, offsets: Float32Array, siteScale: number, dt: number, positions: Float32Array): void {
    let any = false;
    const step = dt / BLEND_SECONDS;
    for (let i = 0; i < LIMBS.length; i++) {
      const limb = LIMBS[i];
      const wanted = reliable[limb.root] === 1 && reliable[limb.end] === 1 && reliable[limb.middle] === 0;
      this.weights[i] = wanted ? Math.min(1, this.weights[i] + step) : Math.max(0, this.weights[i] - step);
      if (this.weights[i] > 0) any = true;
    }
    if (!any) return;
    forwardKinematics(rotations, rootPosition, offsets, positions, this.world);
    for (let i = 0; i < LIMBS.length; i++) {
      const weight = this.weights[i];
      if (weight <= 0) continue;
      const limb = LIMBS[i];
      rootJoint.fromArray(positions as unknown as number[], limb.upperBone * 3);
      middleJoint.fromArray(positions as unknown as number[], limb.lowerBone * 3);
      endJoint.fromArray(positions as unknown as number[], limb.endBone * 3);
      endWorld.fromArray(this.world as unknown as number[], limb.endBone * 4);
      // The sensed end is the end bone's site (a hand's palm), not its joint: move the joint by
      // the gap between where the site is drawn and where it was sensed.
      site.fromArray(SENSOR_SITE_OFFSETS as unknown as number[], limb.end * 3).multiplyScalar(siteScale).applyQuaternion(endWorld).add(endJoint);
      goal.fromArray(sensedJoints as unknown as number[], limb.end * 3).sub(site).add(endJoint);
      goal.lerp(endJoint, 1 - smoothstep(weight));
      solveTwoBoneIk(rootJoint, middleJoint, endJoint, goal, upperCorrection, lowerCorrection);
      parentWorld.fromArray(this.world as unknown as number[], BONE_PARENT[limb.upperBone] * 4);
      upperWorld.fromArray(this.world as unknown as number[], limb.upperBone * 4).premultiply(upperCorrection);
      lowerWorld.fromArray(this.world as unknown as number[], limb.lowerBone * 4).premultiply(lowerCorrection);
      local.copy(parentWorld).invert().multiply(upperWorld).normalize().toArray(rotations as unknown as number[], limb.upperBone * 4);
      local.copy(upperWorld).invert().multiply(lowerWorld).normalize().toArray(rotations as unknown as number[], limb.lowerBone * 4);
      local.copy(lowerWorld).invert().multiply(endWorld).normalize().toArray(rotations as unknown as number[], limb.endBone * 4);
    }
    forwardKinematics(rotations, rootPosition, offsets, positions, this.world);
  }
}
