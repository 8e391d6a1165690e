import type { CanonicalBoneName } from '../skeleton/canonicalSkeleton';

/**
 * How CMU's 31-joint skeleton (B. Hahne's MotionBuilder-friendly names) maps onto the canonical
 * bones. Each canonical bone takes the world rotation of `source`; `target` is the source joint
 * the bone points at in the rest pose (its direction is matched to the canonical bone's rest
 * direction when retargeting). `null` target means "no alignment" (the root).
 *
 * CMU's Neck and Neck1 (lower and upper neck) become one canonical neck; LHipJoint/RHipJoint
 * (pelvis-to-hip bones that carry no rotation) and the finger joints are not used.
 */
export interface CmuBoneSource {
  readonly source: string;
  readonly target: string | null;
}

export const CMU_TO_CANONICAL: Readonly<Record<CanonicalBoneName, CmuBoneSource>> = Object.freeze({
  hips: { source: 'Hips', target: null },
  spine: { source: 'LowerBack', target: 'Spine' },
  chest: { source: 'Spine', target: 'Spine1' },
  upperChest: { source: 'Spine1', target: 'Neck' },
  neck: { source: 'Neck', target: 'Head' },
  head: { source: 'Head', target: 'Head/end' },
  leftShoulder: { source: 'LeftShoulder', target: 'LeftArm' },
  leftUpperArm: { source: 'LeftArm', target: 'LeftForeArm' },
  leftLowerArm: { source: 'LeftForeArm', target: 'LeftHand' },
  leftHand: { source: 'LeftHand', target: 'LeftFingerBase' },
  rightShoulder: { source: 'RightShoulder', target: 'RightArm' },
  rightUpperArm: { source: 'RightArm', target: 'RightForeArm' },
  rightLowerArm: { source: 'RightForeArm', target: 'RightHand' },
  rightHand: { source: 'RightHand', target: 'RightFingerBase' },
  leftUpperLeg: { source: 'LeftUpLeg', target: 'LeftLeg' },
  leftLowerLeg: { source: 'LeftLeg', target: 'LeftFoot' },
  leftFoot: { source: 'LeftFoot', target: 'LeftToeBase' },
  leftToes: { source: 'LeftToeBase', target: 'LeftToeBase/end' },
  rightUpperLeg: { source: 'RightUpLeg', target: 'RightLeg' },
  rightLowerLeg: { source: 'RightLeg', target: 'RightFoot' },
  rightFoot: { source: 'RightFoot', target: 'RightToeBase' },
  rightToes: { source: 'RightToeBase', target: 'RightToeBase/end' },
});
